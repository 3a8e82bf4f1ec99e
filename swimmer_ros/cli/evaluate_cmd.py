"""``swimmer evaluate``: one gait (or a batch) from rest to steady state, with its metrics."""
from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import fields

from swimmer_ros.errors import SwimmerError
from swimmer_ros.gaits.families import GAIT_FAMILIES, Gait, gait_from_dict
from swimmer_ros.physics.evaluate import (
    STEADY_MODES,
    SimSettings,
    maneuver_metrics,
    simulate,
    steady_state_dicts,
)
from swimmer_ros.physics.params import ACCEL_PERP_MODES, INERTIA_MODES, LATERAL_DRAG_MODES, SwimmerParams

NAME = "evaluate"
HELP = "Evaluate gaits from rest to steady state and print speed, power and transport economy."

# Gait fields settable from the command line: option -> (field, parser).
_LIST = "list"
_GAIT_OPTIONS = {
    "period": float, "amplitude": float, "exponent": float, "wavelength": float,
    "offset": float, "ramp_time": float, "nodes": _LIST, "phase_nodes": _LIST,
    "amplitudes": _LIST, "phases": _LIST, "offsets": _LIST, "spline_bc": str,
}
_ACCELERATION_WINDOW = 1.5  # [s] the thesis's manoeuvre length (Ch. 5.2.2)


def _float_list(text: str) -> list[float]:
    try:
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated numbers, got {text!r}") from None


def add_arguments(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("gait (defaults: the thesis's Fig. 2.6 gait)")
    g.add_argument("--gait", choices=list(GAIT_FAMILIES), default="exponential")
    for name, kind in _GAIT_OPTIONS.items():
        opt = "--" + name.replace("_", "-")
        if kind is _LIST:
            g.add_argument(opt, type=_float_list, metavar="A,B,...")
        else:
            g.add_argument(opt, type=kind)
    m = p.add_argument_group("model (docs/physics.md)")
    m.add_argument("--links", type=int, default=SwimmerParams.n_links)
    m.add_argument("--a-perp", choices=ACCEL_PERP_MODES, default=SwimmerParams.accel_perp)
    m.add_argument("--lateral-drag", choices=LATERAL_DRAG_MODES, default=SwimmerParams.lateral_drag)
    m.add_argument("--inertia", choices=INERTIA_MODES, default=SwimmerParams.inertia)
    s = p.add_argument_group("integration")
    s.add_argument("--steps-per-cycle", type=int, default=SimSettings.steps_per_cycle)
    s.add_argument("--tol", type=float, default=SimSettings.tol,
                   help="relative cycle-to-cycle speed change that counts as steady (default 0.01)")
    s.add_argument("--max-cycles", type=int, default=SimSettings.max_cycles)
    s.add_argument("--steady", choices=STEADY_MODES, default=SimSettings.steady,
                   help="the periodic orbit itself (default; closed to --orbit-tol) or the "
                        "thesis's rule (--tol, from rest)")
    s.add_argument("--orbit-tol", type=float, default=SimSettings.orbit_tol,
                   help="relative change of the head-frame velocity over one period at which "
                        "the orbit counts as closed (default 1e-8)")
    s.add_argument("--window", type=float,
                   help="also report start-from-rest acceleration metrics over this many seconds "
                        f"(default {_ACCELERATION_WINDOW} s for the acceleration gait)")
    p.add_argument("--batch", metavar="FILE",
                   help="JSON lines, one gait per line with the option names as keys ('-' = stdin); "
                        "prints one JSON line of metrics per gait, in order")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _gait_from_args(args: argparse.Namespace) -> Gait:
    spec = {"gait": args.gait}
    valid = {f.name for f in fields(GAIT_FAMILIES[args.gait])}
    for name in _GAIT_OPTIONS:
        value = getattr(args, name)
        if value is None:
            continue
        if name not in valid:
            raise SwimmerError(f"--{name.replace('_', '-')} does not apply to --gait {args.gait}; "
                               f"it takes {', '.join('--' + v.replace('_', '-') for v in sorted(valid))}")
        spec[name] = value
    return gait_from_dict(spec, where="options")


def _read_batch(path: str) -> list[Gait]:
    try:
        stream = sys.stdin if path == "-" else open(path, encoding="utf-8")
    except OSError as exc:
        raise SwimmerError(f"--batch {path}: cannot open: {exc.strerror}") from None
    gaits = []
    with stream:
        for lineno, line in enumerate(stream, 1):
            if not line.strip():
                continue
            try:
                spec = json.loads(line)
            except json.JSONDecodeError as exc:
                raise SwimmerError(f"--batch {path}: line {lineno}: not valid JSON ({exc.msg})") from None
            gaits.append(gait_from_dict(spec, where=f"--batch {path}: line {lineno}"))
    if not gaits:
        raise SwimmerError(f"--batch {path}: no gaits in the file")
    return gaits


def _jsonable(row: dict) -> dict:
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in row.items()}


def run(args: argparse.Namespace) -> int:
    params = SwimmerParams(n_links=args.links, accel_perp=args.a_perp,
                           lateral_drag=args.lateral_drag, inertia=args.inertia)
    settings = SimSettings(steps_per_cycle=args.steps_per_cycle, tol=args.tol,
                           max_cycles=args.max_cycles, steady=args.steady,
                           orbit_tol=args.orbit_tol)
    gaits = _read_batch(args.batch) if args.batch else [_gait_from_args(args)]
    rows = steady_state_dicts(gaits, params, settings)
    for gait, row in zip(gaits, rows):
        window = args.window if args.window is not None else (
            _ACCELERATION_WINDOW if gait.name == "acceleration" else None)
        if window is not None:
            traj = simulate([gait], window, params, settings.steps_per_cycle)[0]
            row.update(maneuver_metrics(traj, window))
    if args.batch:
        for row in rows:
            print(json.dumps(_jsonable(row)))
    elif args.json:
        print(json.dumps(_jsonable({"gait": gaits[0].to_dict(), **rows[0]})))
    else:
        print(f"gait: {json.dumps(gaits[0].to_dict())}")
        for key, value in rows[0].items():
            print(f"  {key:17s} {value:.6g}" if isinstance(value, float) else f"  {key:17s} {value}")
        if not rows[0]["converged"]:
            print(f"  warning: no steady state ({rows[0]['status']}) within "
                  f"{settings.max_cycles} cycles", file=sys.stderr)
    return 0
