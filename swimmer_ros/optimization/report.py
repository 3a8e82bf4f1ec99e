"""The reproduction report: ``docs/reproduction.md`` and its figures, from study outputs.

Every number in the "ours" columns is read from the run documents under the studies
folder; the "thesis" column is ``summary.THESIS``. Sections for studies without finished
runs say so instead of inventing anything. A hand-written discussion (``notes``) may be
appended verbatim.
"""
from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path

import numpy as np

from swimmer_ros import __version__
from swimmer_ros.gaits.families import joint_positions
from swimmer_ros.optimization import plots
from swimmer_ros.optimization.runs import flat_fraction
from swimmer_ros.optimization.studies import DEFAULT_BUDGETS, STUDIES
from swimmer_ros.optimization.summary import (
    THESIS,
    amplitudes,
    by_group,
    efficiency_rows,
    limit_speed,
    spread,
)
from swimmer_ros.optimization.tables import study_docs
from swimmer_ros.physics.params import SwimmerParams

_THESIS_BUDGET = {"efficiency": "200 x 600", "acceleration": "200 x 600, 10 runs",
                  "algorithms": "100 x 300, 10 runs per algorithm and speed",
                  "parameterisations": "not stated", "braking": "none (not in the thesis)"}


def _fmt(value: float, digits: int = 3) -> str:
    return "n/a" if value is None or not math.isfinite(value) else f"{value:.{digits}g}"


def _thesis_text(value) -> str:
    return f"{value[0]:g}-{value[1]:g}" if isinstance(value, tuple) else f"{value:g}"


def _difference(ours, thesis) -> str:
    """How ours (a number or a (low, high) range) differs from the thesis's number or range."""
    if ours is None:
        return "not computed (no runs)"
    lo, hi = (ours, ours) if not isinstance(ours, tuple) else ours
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return "not reached in our runs" if not math.isfinite(lo) else "n/a"
    t_lo, t_hi = (thesis, thesis) if not isinstance(thesis, tuple) else thesis
    if hi < t_lo:
        gap = t_lo - hi
    elif lo > t_hi:
        gap = lo - t_hi
    else:
        return "agrees (overlaps)" if isinstance(thesis, tuple) or lo != hi else "equal"
    sign = "+" if lo > t_hi else "-"
    return f"{sign}{_fmt(gap)} ({sign}{100 * gap / max(abs(t_lo), abs(t_hi)):.0f} %)"


class _Report:
    def __init__(self, studies: Path, figures: Path, link_prefix: str) -> None:
        self.docs = {s: study_docs(studies, s) for s in STUDIES}
        self.figures = figures
        self.link = link_prefix
        self.lines: list[str] = []
        self.ours: dict[str, object] = {}
        self.params = SwimmerParams()

    def add(self, *lines: str) -> None:
        self.lines.extend(lines)

    def figure(self, name: str, fig, caption: str) -> None:
        plots.save(fig, self.figures / name)
        self.add(f"![{caption}]({self.link}{name})", "", f"*{caption}*", "")

    def table(self, header: list[str], rows: list[list[str]]) -> None:
        self.add("| " + " | ".join(header) + " |", "|" + "---|" * len(header))
        self.add(*("| " + " | ".join(r) + " |" for r in rows), "")

    # ---- sections ------------------------------------------------------------------
    def budgets(self) -> None:
        self.add("## Budgets and convergence evidence", "",
                 "Budgets are population x iterations per run. *Gain in last 25 %/50 %* is the "
                 "largest share of a run's final best fitness gained over the last quarter/half "
                 "of its iterations, over the study's runs: near 0 means the histories were "
                 "flat there, so a shorter run would have ended at the same optimum.", "")
        rows = []
        for study in STUDIES:
            docs = self.docs[study]
            if not docs:
                rows.append([study, "-", _THESIS_BUDGET[study], "0", "-", "-", "-"])
                continue
            budgets = sorted({f"{d['spec']['population']} x {d['spec']['iterations']}"
                              for d in docs.values()})
            histories = [d["history"]["best_so_far"] for d in docs.values()
                         if d["best_fitness"] > 0]
            q = max((flat_fraction(h, 0.25) for h in histories), default=math.nan)
            half = max((flat_fraction(h, 0.5) for h in histories), default=math.nan)
            seconds = sum(d["provenance"]["compute_seconds"] for d in docs.values())
            rows.append([study, ", ".join(budgets), _THESIS_BUDGET[study], str(len(docs)),
                         f"{100 * q:.3f} %", f"{100 * half:.3f} %", f"{seconds / 60:.1f} min"])
        self.table(["study", "our budget", "thesis budget", "runs", "gain in last 25 %",
                    "gain in last 50 %", "compute"], rows)
        eff = self.docs["efficiency"]
        if eff:
            curves = [(n, d["history"]) for n, d in sorted(eff.items()) if d["best_fitness"] > 0]
            self.figure("convergence_efficiency.png",
                        plots.curves_figure(curves, "Efficiency study: best so far / final best"),
                        "Convergence of every efficiency run (1 = the run's final best).")
        acc = self.docs["acceleration"]
        if acc:
            self.figure("convergence_acceleration.png",
                        plots.curves_figure(sorted((n, d["history"]) for n, d in acc.items()),
                                            "Acceleration study: best so far / final best"),
                        "Convergence of every acceleration run.")

    def algorithms(self) -> None:
        self.add("## Algorithm comparison (thesis Ch. 3.4, Fig. 3.9)", "")
        docs = self.docs["algorithms"]
        if not docs:
            self.add("No finished runs yet.", "")
            return
        groups = by_group(docs, lambda d: (d["spec"]["desired_speed"], d["spec"]["algorithm"]))
        rows = []
        for (v, alg), group in sorted(groups.items()):
            te = [d["metrics"]["steady"]["te_abs"] for d in group if d["best_fitness"] > 0]
            lo, med, hi = spread(te)
            rows.append([f"{v:g}", alg, str(len(group)), str(len(te)), _fmt(hi, 4), _fmt(med, 4),
                         _fmt(lo, 4)])
            if alg == "pso":
                self.ours[f"pso_te_{v:g}"] = med
        self.table(["speed [m/s]", "algorithm", "runs", "feasible", "best TE [m/J]",
                    "median", "worst"], rows)
        for v in sorted({k[0] for k in groups}):
            series = []
            for alg in ("pso", "ga", "cmaes"):
                group = groups.get((v, alg), [])
                series.append((alg, np.arange(1, len(group) + 1),
                               np.array([d["best_fitness"] for d in group])))
            self.figure(f"fig_3_9_algorithms_v{v:.2f}.png",
                        plots.scatter_figure(series, "run", "best fitness = transport economy [m/J]",
                                             f"4-parameter gait at {v:g} m/s"),
                        f"Best fitness of every run at {v:g} m/s (like Fig. 3.9).")

    def parameterisations(self) -> None:
        self.add("## Parameterisation comparison (thesis Figs. 4.3-4.4)", "")
        docs = self.docs["parameterisations"]
        if not docs:
            self.add("No finished runs yet.", "")
            return
        groups = by_group(docs, lambda d: d["spec"]["parameterisation"])
        speeds = sorted({d["spec"]["desired_speed"] for d in docs.values()})
        names = [n for n in ("fourier-wave", "flapping", "spline-ap", "spline-a") if n in groups]

        def te(name, v):
            hit = [d for d in groups[name] if d["spec"]["desired_speed"] == v and d["best_fitness"] > 0]
            return hit[0]["metrics"]["steady"]["te_abs"] if hit else math.nan

        values = {n: np.array([te(n, v) for v in speeds]) for n in names}
        self.table(["parameterisation", *(f"TE at {v:g} m/s [m/J]" for v in speeds)],
                   [[n, *(_fmt(x, 4) for x in values[n])] for n in names])
        labels = [f"{v:g} m/s" for v in speeds]
        self.figure("fig_4_3_parameterisations.png",
                    plots.bars_figure(labels, [(n, values[n]) for n in names], "transport economy [m/J]",
                                      "Optimal transport economy per parameterisation"),
                    "Transport economy per parameterisation (like Fig. 4.3).")
        if "fourier-wave" in values:
            base = values["fourier-wave"]
            self.figure("fig_4_4_parameterisations_relative.png",
                        plots.bars_figure(labels, [(n, values[n] / base) for n in names],
                                          "TE / Fourier-wave TE", "Relative to the Fourier-wave gait"),
                        "Transport economy relative to the Fourier-wave gait (like Fig. 4.4).")

    def efficiency(self) -> None:
        self.add("## Efficiency study (thesis Ch. 4.2, Figs. 4.5-4.10)", "")
        docs = self.docs["efficiency"]
        rows = {w: efficiency_rows(docs, w) for w in ("absolute", "net")}
        if not any(rows.values()):
            self.add("No finished runs yet.", "")
            return
        table = []
        for w, rs in rows.items():
            for r in rs:
                table.append([w, f"{r.desired_speed:g}", _fmt(r.speed, 4), _fmt(r.frequency, 3),
                              _fmt(r.wavelength, 3), _fmt(r.transport_economy, 4),
                              _fmt(r.strouhal, 3), f"{100 * r.tail_gain:.3f} %"])
        self.table(["work", "V_d [m/s]", "V [m/s]", "f [Hz]", "lambda [m]", "TE [m/J]", "St",
                    "gain in last 25 %"], table)
        limits = {w: limit_speed(rs) for w, rs in rows.items()}
        vlines = [(v, f"{w} at limit") for w, v in limits.items() if math.isfinite(v)]

        def series(attr):
            return [(w, np.array([r.desired_speed for r in rs]), np.array([getattr(r, attr) for r in rs]))
                    for w, rs in rows.items() if rs]

        for name, attr, label, logy, fig in (
                ("fig_4_5_frequency.png", "frequency", "frequency [Hz]", False, "4.5"),
                ("fig_4_6_wavelength.png", "wavelength", "wavelength [m]", False, "4.6"),
                ("fig_4_7_transport_economy.png", "transport_economy", "transport economy [m/J]",
                 True, "4.7"),
                ("fig_4_8_strouhal.png", "strouhal", "Strouhal number", False, "4.8")):
            self.figure(name, plots.series_figure("desired speed [m/s]", label, f"Optimal {label}",
                                                  series(attr), vlines, logy),
                        f"Optimal {label} against speed, with and without energy recovery "
                        f"(like Fig. {fig}).")
        s = joint_positions(self.params)
        for w, fig in (("absolute", "4.9"), ("net", "4.10")):
            if rows[w]:
                self.figure(f"fig_{fig.replace('.', '_')}_amplitudes_{w}.png",
                            plots.profiles_figure(s, [(f"{r.desired_speed:g} m/s", r.amplitudes)
                                                      for r in rows[w]], f"Amplitude curves, {w} work"),
                            f"Optimal joint amplitude curves, {w} work (like Fig. {fig}; all speeds).")
        self._efficiency_figures(rows, limits)

    def _efficiency_figures(self, rows, limits) -> None:
        absolute, net = rows["absolute"], rows["net"]
        self.ours["limit_abs"] = limits["absolute"] if absolute else None
        self.ours["limit_net"] = limits["net"] if net else None
        if absolute:
            self.ours["wl_abs"] = spread(r.wavelength for r in absolute)[::2]
            self.ours["st_abs"] = float(np.mean([r.strouhal for r in absolute if not r.at_limit]
                                                or [math.nan]))
        if net:
            self.ours["wl_net"] = spread(r.wavelength for r in net if not r.at_limit)[::2]
            self.ours["st_net"] = float(np.mean([r.strouhal for r in net if not r.at_limit]
                                                or [math.nan]))
        high = [r.strouhal for r in absolute + net if r.at_limit]
        self.ours["st_high"] = float(np.mean(high)) if high else math.nan
        pairs = [(a, n) for a in absolute for n in net
                 if a.desired_speed == n.desired_speed and not a.at_limit and not n.at_limit]
        if pairs:
            self.ours["recovery"] = float(np.median([n.transport_economy / a.transport_economy
                                                     for a, n in pairs]))

    def acceleration(self) -> None:
        self.add("## Acceleration study (thesis Ch. 5.3, Figs. 5.2-5.3, Table 5.1)", "")
        docs = self.docs["acceleration"]
        if not docs:
            self.add("No finished runs yet.", "")
            return
        rows = []
        for name, d in sorted(docs.items()):
            m, g = d["metrics"]["maneuver"], d["gait"]
            rows.append([name, _fmt(d["best_fitness"], 4), _fmt(m["accel_avg"], 4),
                         _fmt(m["accel_peak"], 3), _fmt(m["window_speed_peak"], 3),
                         _fmt(m["window_power_avg"], 3), _fmt(m["window_power_peak"], 3),
                         _fmt(m["window_joint_power_peak"], 4), _fmt(g["wavelength"], 3),
                         _fmt(g["ramp_time"], 3), _fmt(d["metrics"]["steady"]["speed"], 3)])
        self.table(["run", "fitness", "a_avg [m/s^2]", "a_peak", "v_peak [m/s]", "P_avg [W]",
                    "P_peak [W]", "max joint P [W]", "lambda [m]", "ramp [s]", "steady V [m/s]"], rows)
        best = max(docs.values(), key=lambda d: d["best_fitness"])
        m = best["metrics"]["maneuver"]
        self.ours.update({
            "acc_avg": m["accel_avg"], "acc_peak": m["accel_peak"], "acc_vpeak": m["window_speed_peak"],
            "acc_pavg": m["window_power_avg"], "acc_ppeak": m["window_power_peak"],
            "acc_steady": best["metrics"]["steady"]["speed"],
            "acc_spread": spread(d["metrics"]["maneuver"]["accel_avg"] for d in docs.values())[::2],
            "acc_wl": spread(d["gait"]["wavelength"] for d in docs.values())[::2],
            "acc_ramp": spread(d["gait"]["ramp_time"] for d in docs.values())[::2]})
        names = sorted(docs)
        x = np.arange(1, len(names) + 1)

        def field(key):
            return np.array([docs[n]["gait"][key] for n in names])

        self.figure("fig_5_2_ramp_wavelength.png",
                    plots.series_figure("run", "value", "Acceleration gaits",
                                        [("ramp time [s]", x, field("ramp_time")),
                                         ("wavelength [m]", x, field("wavelength"))]),
                    "Ramp times and wavelengths of the acceleration runs (like Fig. 5.2).")
        s = joint_positions(self.params)
        self.figure("fig_5_3_acceleration_amplitudes.png",
                    plots.profiles_figure(s, [(n, amplitudes(docs[n])) for n in names],
                                          "Acceleration amplitude curves"),
                    "Amplitude curves of the acceleration runs (like Fig. 5.3; all runs).")

    def comparison(self) -> list[str]:
        rows = []
        for key, (label, value, unit, where) in THESIS.items():
            ours = self.ours.get(key)
            text = ("n/a" if ours is None else
                    f"{_fmt(ours[0])}-{_fmt(ours[1])}" if isinstance(ours, tuple) else _fmt(ours))
            ours_text = text if text == "n/a" else f"{text} {unit}".strip()
            rows.append([label, f"{_thesis_text(value)} {unit}".strip(), ours_text,
                         _difference(ours, value), where])
        head = ["quantity", "thesis", "ours", "difference (ours - thesis)", "thesis source"]
        return ["| " + " | ".join(head) + " |", "|" + "---|" * len(head),
                *("| " + " | ".join(r) + " |" for r in rows), ""]


def _benchmark(path: Path | None) -> list[str]:
    if path is None or not path.is_file():
        return ["## Performance", "", "No benchmark result (run `benchmarks/optim_bench.py`).", ""]
    doc = json.loads(path.read_text())
    p = doc["problem"]
    out = ["## Performance (benchmarks/optim_bench.py)", "",
           f"One full-size efficiency run: {p['population']} x {p['iterations']}, spline-A, "
           f"{p['desired_speed']} m/s, absolute work; machine: {doc['machine']['cpus']} CPUs, load "
           f"average before/after {doc['machine']['load_average_before'][0]:.2f}/"
           f"{doc['machine']['load_average_after'][0]:.2f} (the cores are shared). The thesis "
           f"took 10-15 h per run; the target is {doc['target_seconds']:.0f} s.", "",
           "| algorithm | wall time [s] | evaluations/s | best fitness |", "|---|---|---|---|"]
    out += [f"| {r['algorithm']} | {r['seconds']:.1f} | {r['evaluations_per_second']:.0f} | "
            f"{r['best_fitness']:.5g} |" for r in doc["runs"]]
    budgets = list(doc["runs"][0]["best_fitness_per_evaluations"])
    out += ["", "Best fitness reached per evaluation budget (same run):", "",
            "| algorithm | " + " | ".join(budgets) + " |", "|---|" + "---|" * len(budgets)]
    for r in doc["runs"]:
        values = r["best_fitness_per_evaluations"].values()
        out.append(f"| {r['algorithm']} | " + " | ".join(_fmt(v, 5) for v in values) + " |")
    return out + [""]


def write_report(studies: str | Path, out: str | Path, figures: str | Path, *, command: str,
                 benchmark: str | Path | None = None, notes: str | Path | None = None,
                 log: Callable[[str], None] = print) -> Path:
    """Write the markdown report at ``out`` and its PNGs under ``figures``; returns ``out``."""
    out, figures = Path(out), Path(figures)
    figures.mkdir(parents=True, exist_ok=True)
    out.parent.mkdir(parents=True, exist_ok=True)
    prefix = f"{Path(figures).resolve().relative_to(out.parent.resolve())}/" if (
        figures.resolve().is_relative_to(out.parent.resolve())) else f"{figures.resolve()}/"
    report = _Report(Path(studies), figures, prefix)
    for section in (report.budgets, report.efficiency, report.acceleration, report.algorithms,
                    report.parameterisations):
        section()
        log(f"report: {section.__name__} done")
    counts = ", ".join(f"{s}: {len(report.docs[s])}" for s in STUDIES)
    defaults = ", ".join(f"{k} {b.population} x {b.iterations}" for k, b in DEFAULT_BUDGETS.items())
    head = ["# Reproduction of the thesis's optimisation results", "",
            f"Generated by `{command}` (swimmer_ros {__version__}) from the study outputs "
            f"(finished runs: {counts}). Do not edit: rerun the command. Default study budgets: "
            f"{defaults}.", "",
            "Every *ours* value below is computed from our own optimisation runs; the *thesis* "
            "column is what the thesis reports. Objectives are the thesis's with the penalty "
            "subtracted (the thesis prints `F = V/P + C_v`, which would reward slow gaits; its text "
            "says C_v penalises them).", "",
            "## Thesis figures beside ours", "", *report.comparison()]
    text = head + report.lines + _benchmark(None if benchmark is None else Path(benchmark))
    if notes is not None and Path(notes).is_file():
        text += ["## Discussion", "", Path(notes).read_text(encoding="utf-8").strip(), ""]
    out.write_text("\n".join(text) + "\n", encoding="utf-8")
    return out
