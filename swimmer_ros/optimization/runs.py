"""One optimisation run on disk: its specification, checkpoints, resume and outputs.

A run directory holds::

    spec.json         the RunSpec (what is optimised, how, with which budget and seed)
    checkpoint.pkl    optimiser state every ``CHECKPOINT_EVERY`` iterations and on interrupt
    elapsed.json      compute seconds spent so far (kept across resumes)
    history.json      best point, fitness, per-iteration history, metrics of the best gait
    convergence.png   best-so-far and iteration-best fitness against evaluations
    gait.yaml         the best gait (``gait:``), its metrics and provenance; written last,
                      so its presence marks a finished run

Resuming loads the checkpoint and continues bit-identically: the optimiser state holds
the pending population and the random state, and every objective here is deterministic.
"""
from __future__ import annotations

import json
import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np
import yaml

from swimmer_ros import __version__
from swimmer_ros.errors import ParameterError, SwimmerError, check_range
from swimmer_ros.gaits.families import Gait
from swimmer_ros.optim import (
    Executor,
    OptimizationResult,
    Optimizer,
    available_optimizers,
    load_checkpoint,
    make_optimizer,
    run,
    save_checkpoint,
)
from swimmer_ros.optimization import plots
from swimmer_ros.optimization.objectives import (
    MANOEUVRES,
    OBJECTIVES,
    WORK_MODES,
    AccelerationObjective,
    EfficiencyObjective,
    make_objective,
)
from swimmer_ros.optimization.parameterisations import PARAMETERISATIONS, ga_bits
from swimmer_ros.physics.evaluate import STEADY_MODES, SimSettings, steady_state_dicts

CHECKPOINT_EVERY = 10   # iterations between checkpoints
SPEC, CHECKPOINT, ELAPSED, HISTORY, PLOT, GAIT = (
    "spec.json", "checkpoint.pkl", "elapsed.json", "history.json", "convergence.png", "gait.yaml")


class RunError(SwimmerError):
    """A run directory or specification that cannot be used as asked."""


@dataclass(frozen=True)
class RunSpec:
    """objective: "efficiency" | "acceleration" | "braking"; parameterisation: a PARAMETERISATIONS
    name; algorithm: "pso" | "ga" | "cmaes"; desired_speed [m/s] (efficiency; braking: the
    speed it brakes from; acceleration: None);
    work: "absolute" | "net" (efficiency); population and iterations: the budget; seed;
    steady: how the steady state is found, a STEADY_MODES name ("thesis" for a spec.json
    written before the periodic solver, which has no such key)."""

    objective: str
    parameterisation: str
    algorithm: str
    desired_speed: float | None
    work: str
    population: int
    iterations: int
    seed: int
    steady: str = "periodic"

    def __post_init__(self) -> None:
        for name, allowed in (("objective", OBJECTIVES), ("parameterisation", PARAMETERISATIONS),
                              ("algorithm", available_optimizers()), ("work", WORK_MODES),
                              ("steady", STEADY_MODES)):
            if getattr(self, name) not in allowed:
                raise ParameterError(f"RunSpec: {name}={getattr(self, name)!r} is not one of "
                                     f"{', '.join(allowed)}")
        own = self.objective if self.objective in MANOEUVRES else None
        if own != (self.parameterisation if self.parameterisation in MANOEUVRES else None):
            raise ParameterError("RunSpec: the acceleration and braking objectives go with the "
                                 f"parameterisations of their names, got objective="
                                 f"{self.objective!r}, parameterisation={self.parameterisation!r}")
        if self.objective != "acceleration":
            if self.desired_speed is None:
                raise ParameterError(f"RunSpec: the {self.objective} objective needs desired_speed")
            check_range("RunSpec", "desired_speed", self.desired_speed, 0.0, 5.0, "m/s",
                        low_open=True)
        elif self.desired_speed is not None:
            raise ParameterError("RunSpec: desired_speed does not apply to the acceleration "
                                 "objective")
        for name, low in (("population", 2), ("iterations", 1), ("seed", 0)):
            value = getattr(self, name)
            if not isinstance(value, int) or isinstance(value, bool):
                raise ParameterError(f"RunSpec: {name}={value!r} must be an integer")
            check_range("RunSpec", name, value, low, 1e9)

    @classmethod
    def from_dict(cls, data: dict, where: str = "run spec") -> RunSpec:
        names = {f.name for f in fields(cls)}
        if isinstance(data, dict) and "steady" not in data:
            data = {**data, "steady": "thesis"}
        if not isinstance(data, dict) or set(data) != names:
            raise RunError(f"{where}: expected the keys {', '.join(sorted(names))}")
        return cls(**data)

    def objective_fn(self) -> EfficiencyObjective | AccelerationObjective:
        return make_objective(self.objective, self.parameterisation,
                              desired_speed=self.desired_speed, work=self.work,
                              settings=SimSettings(steady=self.steady))

    def optimizer(self) -> Optimizer:
        space = self.objective_fn().space
        options = {"bits": ga_bits(space)} if self.algorithm == "ga" else {}
        return make_optimizer(self.algorithm, space.bounds, population=self.population,
                              seed=self.seed, **options)

    def same_run(self, other: RunSpec) -> bool:
        """Equal apart from the iteration budget (which a resume may extend)."""
        return asdict(self) | {"iterations": 0} == asdict(other) | {"iterations": 0}


def _write_text(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(path)


def _elapsed(directory: Path) -> float:
    path = directory / ELAPSED
    return float(json.loads(path.read_text())["seconds"]) if path.is_file() else 0.0


def _prepare(spec: RunSpec, directory: Path, resume: bool) -> Optimizer:
    """A fresh optimiser, or the checkpointed one when resuming."""
    directory.mkdir(parents=True, exist_ok=True)
    spec_path, ckpt = directory / SPEC, directory / CHECKPOINT
    if spec_path.is_file():
        old = RunSpec.from_dict(json.loads(spec_path.read_text()), str(spec_path))
        if not resume:
            raise RunError(f"{directory} already holds a run; pass --resume to continue it or "
                           "choose another --out")
        if not old.same_run(spec):
            raise RunError(f"{directory} holds a different run ({json.dumps(asdict(old))}); "
                           "resume it with the same settings or choose another --out")
    _write_text(spec_path, json.dumps(asdict(spec), indent=1))
    if resume and ckpt.is_file():
        return load_checkpoint(ckpt)
    return spec.optimizer()


def gait_metrics(spec: RunSpec, best_x: np.ndarray) -> dict:
    """Metrics of the best gait: steady state (efficiency), the manoeuvre plus the steady
    state reached by continuing the gait (acceleration), or the manoeuvre (braking)."""
    objective = spec.objective_fn()
    if spec.objective == "braking":
        return {"maneuver": objective.details(best_x[None, :])[0]}
    gait = objective.space.gait(best_x)
    steady = steady_state_dicts([gait], settings=SimSettings(steady=spec.steady))[0]
    steady["frequency"] = 1.0 / gait.period
    if isinstance(objective, AccelerationObjective):
        return {"maneuver": objective.details(best_x[None, :])[0], "steady": steady}
    return {"steady": steady}


def write_outputs(spec: RunSpec, result: OptimizationResult, directory: Path, command: str,
                  elapsed: float) -> dict:
    """history.json, convergence.png and (last) gait.yaml; returns the history document."""
    objective = spec.objective_fn()
    gait: Gait = objective.space.gait(result.best_x)
    metrics = gait_metrics(spec, result.best_x)
    budget = {"population": spec.population, "iterations": result.iterations,
              "evaluations": result.evaluations}
    provenance = {"command": command, "seed": spec.seed, "algorithm": spec.algorithm,
                  "budget": budget, "fitness": result.best_fitness, "objective": spec.objective,
                  "parameterisation": spec.parameterisation, "desired_speed": spec.desired_speed,
                  "work": spec.work, "swimmer_ros_version": __version__,
                  "compute_seconds": round(elapsed, 2)}
    doc = {"spec": asdict(spec), "provenance": provenance,
           "parameter_names": list(objective.space.names), "best_x": result.best_x.tolist(),
           "best_fitness": result.best_fitness, "gait": gait.to_dict(), "metrics": metrics,
           "history": result.history.as_dict()}
    _write_text(directory / HISTORY, json.dumps(doc, indent=1))
    plots.save(plots.convergence_figure(doc["history"], _title(spec)), directory / PLOT)
    text = yaml.safe_dump({"gait": gait.to_dict(), "metrics": metrics, "provenance": provenance},
                          sort_keys=False, width=100)
    _write_text(directory / GAIT, text)
    return doc


def _title(spec: RunSpec) -> str:
    where = (f" at {spec.desired_speed:g} m/s, {spec.work} work" if spec.objective == "efficiency"
             else f" from {spec.desired_speed:g} m/s" if spec.objective == "braking" else "")
    return f"{spec.algorithm} {spec.parameterisation} {spec.objective}{where}, seed {spec.seed}"


def optimise(spec: RunSpec, directory: str | Path, *, command: str, resume: bool = False,
             executor: Executor | None = None,
             progress: Callable[[Optimizer], None] | None = None) -> dict:
    """Run (or continue) ``spec`` in ``directory`` and write its outputs; returns the history
    document. ``progress(optimizer)`` is called after every iteration. On KeyboardInterrupt
    the optimiser is checkpointed before the interrupt propagates."""
    directory = Path(directory)
    optimizer = _prepare(spec, directory, resume)
    objective = spec.objective_fn()
    spent = _elapsed(directory)
    start = time.perf_counter()

    def checkpoint() -> None:
        save_checkpoint(optimizer, directory / CHECKPOINT)
        seconds = spent + time.perf_counter() - start
        _write_text(directory / ELAPSED, json.dumps({"seconds": seconds}))

    def after_iteration(opt: Optimizer) -> None:
        if progress is not None:
            progress(opt)
        if opt.iteration % CHECKPOINT_EVERY == 0:
            checkpoint()

    try:
        result = run(optimizer, objective, spec.iterations, executor=executor,
                     callback=after_iteration)
    except KeyboardInterrupt:
        checkpoint()
        raise
    checkpoint()
    return write_outputs(spec, result, directory, command, _elapsed(directory))


def read_history(directory: str | Path) -> dict:
    """The history document of a finished run."""
    path = Path(directory) / HISTORY
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise RunError(f"{path}: cannot read: {exc.strerror}") from None
    except json.JSONDecodeError as exc:
        raise RunError(f"{path}: not valid JSON ({exc.msg})") from None


def flat_fraction(best_so_far: list[float], tail: float = 0.25) -> float:
    """Share of the final best fitness gained over the last ``tail`` of the run, in [0, 1]:
    0 means the history was flat there; 1 that the run was still penalised (or at zero)
    when that part began."""
    values = np.asarray(best_so_far, dtype=float)
    k = min(len(values) - 1, max(0, int(math.floor(len(values) * (1.0 - tail))) - 1))
    final = values[-1]
    if final <= 0:
        return 1.0
    return float(min(1.0, (final - values[k]) / final))
