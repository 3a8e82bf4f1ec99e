"""Plots of closed-loop runs (matplotlib, Agg): speed traces, ripple sweeps, controllers side by
side, paths with waypoints."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def plot_speed_steps(runs: Sequence[tuple[str, dict]], path: Path, title: str) -> None:
    """runs: (label, record-like mapping with t, speed, desired_speed, set_point, frequency)."""
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for label, r in runs:
        line, = axes[0].plot(r["t"], r["speed"], label=label)
        axes[0].plot(r["t"], r["desired_speed"], "--", color=line.get_color(), lw=0.8)
        axes[1].plot(r["t"], r["set_point"], color=line.get_color())
        axes[2].plot(r["t"], r["frequency"], color=line.get_color())
    axes[0].set_ylabel("speed [m/s]\n(cycle avg; dashed: set)")
    axes[1].set_ylabel("amplitude set point")
    axes[2].set_ylabel("frequency [Hz]")
    axes[2].set_xlabel("time [s]")
    axes[0].legend(loc="lower right", fontsize=8)
    axes[0].set_title(title)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_ripple(sweeps: Sequence[tuple[str, Sequence[dict]]], path: Path) -> None:
    """sweeps: (label, ripple records of runner.ripple) -> ripple and energy against set speed."""
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    _ripple_axes(axes, sweeps)
    axes[0].set_title("steady state at each set speed (last 5 s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _ripple_axes(axes: Sequence[plt.Axes], sweeps: Sequence[tuple[str, Sequence[dict]]]) -> None:
    for label, records in sweeps:
        v = [m["set_speed"] for m in records]
        for ax, key in zip(axes, ("speed_ripple_percent", "set_point_ripple", "energy_excess_percent")):
            ax.plot(v, [np.nan if m[key] is None else m[key] for m in records], "o-", label=label)
    axes[0].set_ylabel("speed ripple\n[% of set speed]")
    axes[1].set_ylabel("set-point ripple\n(peak-to-peak)")
    axes[2].set_ylabel("energy per meter\nvs efficient gait [%]")
    axes[2].axhline(0.0, color="k", lw=0.6)
    axes[-1].set_xlabel("set speed [m/s]")
    axes[0].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)


def plot_comparison(traces: Mapping[str, Mapping[str, Sequence[tuple[str, dict]]]],
                    sweeps: Mapping[str, Sequence[dict]], path: Path) -> None:
    """Controllers side by side. traces: controller -> scenario -> (label, record-like mapping);
    one speed panel per scenario, a line style per controller, a color per run. sweeps:
    controller -> ripple records, plotted against set speed on the right."""
    scenarios = list(dict.fromkeys(s for runs in traces.values() for s in runs))
    rows = max(len(scenarios), 3 if sweeps else 1)
    fig, axes = plt.subplots(rows, 2 if sweeps else 1, figsize=(14 if sweeps else 8, 3 * rows),
                             squeeze=False)
    styles = ("-", "--", ":", "-.")
    for ax, scenario in zip(axes[:, 0], scenarios):
        for style, (controller, runs) in zip(styles, traces.items()):
            for k, (label, r) in enumerate(runs.get(scenario, ())):
                color = f"C{k}"
                ax.plot(r["t"], r["speed"], style, color=color, label=f"{controller}: {label}")
                ax.plot(r["t"], r["desired_speed"], color="0.5", lw=0.6)
        ax.set_title(scenario, fontsize=10)
        ax.set_ylabel("speed [m/s]\n(cycle avg)")
        ax.legend(fontsize=7, loc="lower right")
        ax.grid(alpha=0.3)
    for ax in axes[len(scenarios):, 0]:
        ax.set_visible(False)
    axes[len(scenarios) - 1, 0].set_xlabel("time [s]")
    if sweeps:
        _ripple_axes(axes[:3, 1], list(sweeps.items()))
        axes[0, 1].set_title("steady state at each set speed (last 5 s)", fontsize=10)
        for ax in axes[3:, 1]:
            ax.set_visible(False)
    fig.suptitle("controllers side by side: " + " vs ".join(traces))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_mission(r: dict, waypoints: np.ndarray, path: Path, title: str) -> None:
    """Path with waypoints (left) and speed vs desired speed and cross-track error (right)."""
    fig = plt.figure(figsize=(12, 5))
    ax = fig.add_subplot(1, 2, 1)
    ax.plot(waypoints[:, 0], waypoints[:, 1], "k--", lw=0.8, label="path")
    ax.plot(waypoints[:, 0], waypoints[:, 1], "ks")
    for i, (wx, wy) in enumerate(waypoints):
        ax.annotate(f"WP{i}", (wx, wy), textcoords="offset points", xytext=(5, 5))
    ax.plot(r["x"], r["y"], label="swimmer (center of mass)")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=8)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax1 = fig.add_subplot(2, 2, 2)
    ax1.plot(r["t"], r["speed"], label="speed (cycle avg)")
    ax1.plot(r["t"], r["desired_speed"], "--", label="desired")
    ax1.set_ylabel("speed [m/s]")
    ax1.legend(fontsize=8)
    ax1.grid(alpha=0.3)
    ax2 = fig.add_subplot(2, 2, 4, sharex=ax1)
    ax2.plot(r["t"], r["cross_track"])
    ax2.set_ylabel("cross-track [m]")
    ax2.set_xlabel("time [s]")
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_run_signals(r: dict, joint_angles: np.ndarray, joint_power: np.ndarray, path: Path,
                     title: str) -> None:
    """Speed vs desired, gait commands, joint angles and per-joint / total power over time."""
    fig, axes = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    t = r["t"]
    axes[0].plot(t, r["speed"], label="speed (cycle avg)")
    axes[0].plot(t, r["raw_speed"], lw=0.5, alpha=0.6, label="speed (raw)")
    axes[0].plot(t, r["desired_speed"], "--", label="desired")
    axes[0].set_ylabel("speed [m/s]")
    axes[0].legend(fontsize=8)
    axes[1].plot(t, r["set_point"], label="amplitude set point")
    axes[1].plot(t, r["frequency"], label="frequency [Hz]")
    axes[1].plot(t, r["offset"], label="turning offset [rad]")
    axes[1].set_ylabel("gait commands")
    axes[1].legend(fontsize=8)
    for j in range(joint_angles.shape[1]):
        axes[2].plot(t, joint_angles[:, j], lw=0.7, label=f"joint {j + 1}")
    axes[2].set_ylabel("joint angle [rad]")
    if joint_angles.shape[1]:
        axes[2].legend(fontsize=6, ncol=5)
    for j in range(joint_power.shape[1]):
        axes[3].plot(t, joint_power[:, j], lw=0.5)
    axes[3].plot(t, r["power_abs"], "k", lw=1.0, label="total |P|")
    axes[3].set_ylabel("joint power [W]")
    axes[3].set_xlabel("time [s]")
    axes[3].legend(fontsize=8)
    axes[0].set_title(title)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
