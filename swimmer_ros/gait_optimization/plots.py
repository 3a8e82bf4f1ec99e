"""Matplotlib figures (Agg) of runs and studies; each function returns a Figure.

Penalized fitness values (below ``PENALIZED_BELOW``) are not drawn: they are ten orders of
magnitude below the feasible ones and would flatten every curve.
"""
from __future__ import annotations

from collections.abc import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

PENALIZED_BELOW = -1.0


def _feasible(values: Sequence[float]) -> np.ndarray:
    v = np.asarray(values, dtype=float)
    return np.where(v >= PENALIZED_BELOW, v, np.nan)


def convergence_figure(history: dict, title: str, empty_note: str | None = None) -> Figure:
    """Best-so-far and iteration-best fitness against evaluations, from ``History.as_dict()``.
    If every value is penalized the axes say so, with ``empty_note`` (the reason) below."""
    fig, ax = plt.subplots(figsize=(6, 3.6), layout="constrained")
    evals = np.asarray(history["evaluations"])
    best = _feasible(history["best_so_far"])
    ax.plot(evals, _feasible(history["iteration_best"]), lw=0.8, alpha=0.6, label="iteration best")
    ax.plot(evals, best, lw=1.6, label="best so far")
    if np.isnan(best).all():
        note = "nothing to draw: every fitness is penalized"
        ax.text(0.5, 0.5, note + (f"\n{empty_note}" if empty_note else ""), transform=ax.transAxes,
                ha="center", va="center", fontsize=8, wrap=True)
    ax.set_xlabel("evaluations")
    ax.set_ylabel("fitness")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def curves_figure(histories: Sequence[tuple[str, dict]], title: str, relative: bool = True) -> Figure:
    """Best-so-far fitness of several runs against the fraction of the run; ``relative``
    divides by each run's final best (1 = final), which shows where histories go flat."""
    fig, ax = plt.subplots(figsize=(6, 3.6), layout="constrained")
    for label, history in histories:
        best = np.asarray(history["best_so_far"], dtype=float)
        y = _feasible(best / best[-1] if relative and best[-1] > 0 else best)
        ax.plot(np.arange(1, best.size + 1) / best.size, y, lw=1.0, label=label)
    ax.set_xlabel("fraction of the run (iterations)")
    ax.set_ylabel("best so far / final best" if relative else "best so far")
    if relative:
        ax.set_ylim(0.8, 1.01)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    if len(histories) <= 12:
        ax.legend(fontsize=7, ncol=2)
    return fig


def series_figure(x_label: str, y_label: str, title: str,
                  series: Sequence[tuple[str, np.ndarray, np.ndarray]],
                  vlines: Sequence[tuple[float, str]] = (), logy: bool = False) -> Figure:
    """Lines with markers (label, x, y), optional vertical markers (x, label)."""
    fig, ax = plt.subplots(figsize=(6, 3.6), layout="constrained")
    for label, x, y in series:
        ax.plot(x, y, "o-", ms=4, label=label)
    for x, label in vlines:
        ax.axvline(x, ls="--", lw=0.8, color="grey")
        ax.text(x, ax.get_ylim()[1], label, fontsize=7, rotation=90, va="top", ha="right")
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    if series:
        ax.legend(fontsize=8)
    return fig


def profiles_figure(s: np.ndarray, profiles: Sequence[tuple[str, np.ndarray]], title: str) -> Figure:
    """Joint amplitude profiles (label, (J,) [rad]) against body position s (J,) [m]."""
    fig, ax = plt.subplots(figsize=(6, 3.6), layout="constrained")
    for label, amp in profiles:
        ax.plot(s, amp, "o-", ms=3, lw=1.2, label=label)
    ax.set_xlabel("joint position s [m] (head at 0)")
    ax.set_ylabel("joint amplitude [rad]")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    return fig


def scatter_figure(groups: Sequence[tuple[str, np.ndarray, np.ndarray]], x_label: str,
                   y_label: str, title: str) -> Figure:
    """Points (label, x, y) per group, e.g. final fitness per run (Fig. 3.9)."""
    fig, ax = plt.subplots(figsize=(6, 3.6), layout="constrained")
    for label, x, y in groups:
        ax.plot(x, y, "o", ms=5, alpha=0.75, label=label)
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def bars_figure(categories: Sequence[str], groups: Sequence[tuple[str, np.ndarray]], y_label: str,
                title: str) -> Figure:
    """Grouped bars: one group of len(categories) values per (label, values)."""
    fig, ax = plt.subplots(figsize=(6, 3.6), layout="constrained")
    width = 0.8 / max(1, len(groups))
    x = np.arange(len(categories))
    for k, (label, values) in enumerate(groups):
        ax.bar(x + (k - (len(groups) - 1) / 2) * width, values, width, label=label)
    ax.set_xticks(x, categories)
    ax.set_ylabel(y_label)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=8)
    return fig


def save(fig: Figure, path) -> None:
    fig.savefig(path, dpi=110)
    plt.close(fig)
