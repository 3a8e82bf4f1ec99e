"""Every gait family the thesis uses, each a small frozen dataclass with its bounds.

Joint j = 1..n-1 (thesis numbering) sits at body coordinate s_j = j L from the
head. Bounds are the thesis's: (3.3) for the exponential gait, (4.2) for the
Fourier gaits, (4.5)/(4.6) for the splines, (5.1) for the acceleration gait;
families the thesis does not bound (serpenoid) take the same ranges. The turning
offset gamma (eq. 5.9) is the ``offset`` field of the traveling-wave families.

Spline amplitude (and phase) profiles pass through equally spaced nodes over
s = L ... (n-1) L. End conditions: "not-a-knot" by default (MATLAB's ``spline``,
which the thesis used), or "natural" (zero curvature at the end nodes). Between
nodes a spline may overshoot the node bounds; the nodes are what is bounded.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import ClassVar

import numpy as np

from swimmer_ros.errors import check_range
from swimmer_ros.gaits.coefficients import GaitCoefficients
from swimmer_ros.gaits.errors import GaitParameterError
from swimmer_ros.physics.params import SwimmerParams

PERIOD_RANGE = (1.0, 5.0)            # [s] (3.3), (4.2)
WAVELENGTH_RANGE = (0.2, 3.0)        # [m] (3.3), (4.6)
JOINT_AMPLITUDE_RANGE = (0.0, math.pi / 2)   # [rad] (4.2)
PHASE_RANGE = (0.0, 2 * math.pi)     # [rad] (4.2)
OFFSET_RANGE = (-math.pi / 2, math.pi / 2)   # [rad] (4.2), also bounds gamma
RAMP_RANGE = (0.0, 10.0)             # [s], open at 0
WAVENUMBER_RANGE = (-5.0, 5.0)       # [1/m] braking gait: < 0 head-ward wave, 0 in phase
SPLINE_BCS = ("not-a-knot", "natural")


def _check(gait: Gait, name: str, value: float, bounds: tuple[float, float], unit: str = "",
           low_open: bool = False) -> None:
    check_range(type(gait).__name__, name, float(value), bounds[0], bounds[1], unit,
                low_open=low_open, error=GaitParameterError)


def _check_each(gait: Gait, name: str, values: tuple[float, ...], bounds: tuple[float, float],
                unit: str = "", min_count: int = 1) -> None:
    if len(values) < min_count:
        raise GaitParameterError(
            f"{type(gait).__name__}: {name} needs at least {min_count} values, got {len(values)}")
    for k, v in enumerate(values):
        _check(gait, f"{name}[{k}]", v, bounds, unit)


def _coerce(gait: Gait, name: str, kind: str) -> None:
    """Store numbers as float (and sequences as tuples of float), refusing anything else."""
    value = getattr(gait, name)
    try:
        if kind == "float":
            if isinstance(value, (str, bytes, bool)):
                raise TypeError
            new = float(value)
        else:
            if isinstance(value, (str, bytes)):
                raise TypeError
            new = tuple(float(v) for v in value)
    except (TypeError, ValueError):
        what = "a number" if kind == "float" else "a list of numbers"
        raise GaitParameterError(
            f"{type(gait).__name__}: {name} must be {what}, got {value!r}") from None
    object.__setattr__(gait, name, new)


def _check_spline_amplitude(gait: Gait) -> None:
    """The amplitude spline's ``nodes`` [rad] and ``spline_bc`` of a spline-based family."""
    _check_each(gait, "nodes", gait.nodes, JOINT_AMPLITUDE_RANGE, "rad")
    if gait.spline_bc not in SPLINE_BCS:
        raise GaitParameterError(f"{type(gait).__name__}: spline_bc={gait.spline_bc!r} is not one "
                                 f"of {', '.join(SPLINE_BCS)}")


def joint_positions(params: SwimmerParams) -> np.ndarray:
    """Body coordinate s_j = L_0 + ... + L_{j-1} of joints j = 1..n-1 [m], (n-1,); j L where
    all links are alike (computed so there: a running sum rounds differently)."""
    lengths = params.link_lengths
    if np.all(lengths == lengths[0]):
        return lengths[0] * np.arange(1, params.n_links)
    return np.cumsum(lengths)[:-1]


def spline_profile(nodes: tuple[float, ...], params: SwimmerParams, bc: str) -> np.ndarray:
    """Spline through equally spaced nodes over s = L..(n-1)L, evaluated at the joints, (n-1,)."""
    s = joint_positions(params)
    if len(nodes) == 1:
        return np.full(s.size, nodes[0])
    knots = np.linspace(s[0], s[-1], len(nodes))
    if len(nodes) == 2:
        return np.interp(s, knots, nodes)
    from scipy.interpolate import CubicSpline  # scipy: loaded only where splines are built

    return CubicSpline(knots, nodes, bc_type=bc)(s)


@dataclass(frozen=True)
class Gait:
    """Base of the gait families: period T [s] and start-ramp length [s]."""

    name: ClassVar[str] = ""
    period: float = 1.0
    ramp_time: float = 1.0

    def __post_init__(self) -> None:
        for f in fields(self):
            if f.type in ("float", "tuple[float, ...]"):
                _coerce(self, f.name, f.type)
        _check(self, "period", self.period, PERIOD_RANGE, "s")
        _check(self, "ramp_time", self.ramp_time, RAMP_RANGE, "s", low_open=True)
        self.validate()

    def validate(self) -> None:
        """Family-specific bounds."""

    def joint_sinusoids(self, params: SwimmerParams) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(amplitude, phase, offset), each (n-1,) [rad]."""
        raise NotImplementedError

    def coefficients(self, params: SwimmerParams) -> GaitCoefficients:
        amp, phase, offset = (np.ascontiguousarray(a, dtype=np.float64)
                              for a in self.joint_sinusoids(params))
        return GaitCoefficients(amp, phase, offset, 2.0 * math.pi / self.period, self.ramp_time)

    def to_dict(self) -> dict:
        """The gait as plain data: ``gait_from_dict(g.to_dict()) == g``."""
        out = {"gait": self.name}
        for f in fields(self):
            v = getattr(self, f.name)
            out[f.name] = list(v) if isinstance(v, tuple) else v
        return out

    def _per_joint(self, name: str, values: tuple[float, ...], params: SwimmerParams) -> np.ndarray:
        if len(values) != params.n_joints:
            raise GaitParameterError(
                f"{type(self).__name__}: {name} has {len(values)} values but the swimmer has "
                f"{params.n_joints} joints")
        return np.array(values)


def _wave_phase(wavelength: float, params: SwimmerParams) -> np.ndarray:
    """Phase of A sin[2 pi (s/lambda - t/T)] written as A sin(omega t + phase)."""
    return math.pi - 2.0 * math.pi * joint_positions(params) / wavelength


@dataclass(frozen=True)
class _TravellingWave(Gait):
    """phi_j = A_j sin[2 pi (s_j/lambda - t/T)] + gamma: a wave running head to tail."""

    wavelength: float = 1.0
    offset: float = 0.0

    def validate(self) -> None:
        _check(self, "wavelength", self.wavelength, WAVELENGTH_RANGE, "m")
        _check(self, "offset", self.offset, OFFSET_RANGE, "rad")

    def amplitudes(self, params: SwimmerParams) -> np.ndarray:
        raise NotImplementedError

    def joint_sinusoids(self, params: SwimmerParams):
        amp = self.amplitudes(params)
        return amp, _wave_phase(self.wavelength, params), np.full(params.n_joints, self.offset)


@dataclass(frozen=True)
class Serpenoid(_TravellingWave):
    """Eq. 2.6: phi_j = alpha sin[2 pi (j L/lambda - t/T)]; ``amplitude`` is alpha [rad]."""

    name: ClassVar[str] = "serpenoid"
    amplitude: float = 0.3

    def validate(self) -> None:
        super().validate()
        _check(self, "amplitude", self.amplitude, JOINT_AMPLITUDE_RANGE, "rad")

    def amplitudes(self, params):
        return np.full(params.n_joints, self.amplitude)


@dataclass(frozen=True)
class Exponential(_TravellingWave):
    """Eq. 2.7: phi_j = A exp(beta j L) sin[2 pi (j L/lambda - t/T)], bounds (3.3)."""

    name: ClassVar[str] = "exponential"
    amplitude: float = 0.001
    exponent: float = 7.0

    def validate(self) -> None:
        super().validate()
        _check(self, "amplitude", self.amplitude, (0.0, 0.5), "rad")
        _check(self, "exponent", self.exponent, (0.0, 10.0), "1/m")

    def amplitudes(self, params):
        return self.amplitude * np.exp(self.exponent * joint_positions(params))


@dataclass(frozen=True)
class SplineA(_TravellingWave):
    """Eq. 4.6 (and 5.9 with ``offset``): amplitude A(s) splined through ``nodes`` [rad]."""

    name: ClassVar[str] = "spline"
    nodes: tuple[float, ...] = (0.05, 0.1, 0.2, 0.35, 0.5)
    spline_bc: str = "not-a-knot"

    def validate(self) -> None:
        super().validate()
        _check_spline_amplitude(self)

    def amplitudes(self, params):
        return spline_profile(self.nodes, params, self.spline_bc)


@dataclass(frozen=True)
class Acceleration(SplineA):
    """Eq. 5.1: the spline-A gait with T fixed at 1 s and the ramp time in (0, 1] s optimized."""

    name: ClassVar[str] = "acceleration"

    def validate(self) -> None:
        super().validate()
        _check(self, "period", self.period, (1.0, 1.0), "s")
        _check(self, "ramp_time", self.ramp_time, (0.0, 1.0), "s", low_open=True)


@dataclass(frozen=True)
class Fourier(Gait):
    """Eq. 4.1: one free sinusoid per joint, phi_j = A_j sin(2 pi t/T + alpha_j) + psi_j, bounds (4.2)."""

    name: ClassVar[str] = "fourier"
    amplitudes: tuple[float, ...] = ()
    phases: tuple[float, ...] = ()
    offsets: tuple[float, ...] = ()

    def validate(self) -> None:
        _check_each(self, "amplitudes", self.amplitudes, JOINT_AMPLITUDE_RANGE, "rad")
        _check_each(self, "phases", self.phases, PHASE_RANGE, "rad")
        _check_each(self, "offsets", self.offsets, OFFSET_RANGE, "rad")

    def joint_sinusoids(self, params):
        return (self._per_joint("amplitudes", self.amplitudes, params),
                self._per_joint("phases", self.phases, params),
                self._per_joint("offsets", self.offsets, params))


@dataclass(frozen=True)
class FourierWave(Gait):
    """Eq. 4.3: the Fourier gait without offsets (symmetric about the swimming axis)."""

    name: ClassVar[str] = "fourier-wave"
    amplitudes: tuple[float, ...] = ()
    phases: tuple[float, ...] = ()

    def validate(self) -> None:
        _check_each(self, "amplitudes", self.amplitudes, JOINT_AMPLITUDE_RANGE, "rad")
        _check_each(self, "phases", self.phases, PHASE_RANGE, "rad")

    def joint_sinusoids(self, params):
        amp = self._per_joint("amplitudes", self.amplitudes, params)
        return amp, self._per_joint("phases", self.phases, params), np.zeros_like(amp)


def flapping_free_joints(params: SwimmerParams) -> int:
    """Joints defined freely by the flapping gait: the head half up to and including the center."""
    return (params.n_joints + 1) // 2


@dataclass(frozen=True)
class Flapping(Fourier):
    """Eq. 4.4: the head-half joints (up to the center joint) are free; the tail half mirrors
    them about the center joint (joint n-j copies joint j), so the body flaps symmetrically."""

    name: ClassVar[str] = "flapping"

    def joint_sinusoids(self, params):
        free = flapping_free_joints(params)
        given = tuple(len(v) for v in (self.amplitudes, self.phases, self.offsets))
        if given != (free,) * 3:
            raise GaitParameterError(
                f"Flapping: amplitudes, phases and offsets need {free} values each for "
                f"{params.n_joints} joints, got {given}")
        mirror = [j if j < free else params.n_joints - 1 - j for j in range(params.n_joints)]
        return tuple(np.array(v)[mirror] for v in (self.amplitudes, self.phases, self.offsets))


@dataclass(frozen=True)
class SplineAP(Gait):
    """Eq. 4.5: amplitude A(s) and phase alpha(s) both splined through nodes."""

    name: ClassVar[str] = "spline-ap"
    nodes: tuple[float, ...] = (0.05, 0.1, 0.2, 0.35, 0.5)
    phase_nodes: tuple[float, ...] = (0.0, 1.0, 2.0, 3.0, 4.0)
    spline_bc: str = "not-a-knot"

    def validate(self) -> None:
        _check_spline_amplitude(self)
        _check_each(self, "phase_nodes", self.phase_nodes, PHASE_RANGE, "rad")

    def joint_sinusoids(self, params):
        amp = spline_profile(self.nodes, params, self.spline_bc)
        return amp, spline_profile(self.phase_nodes, params, self.spline_bc), np.zeros_like(amp)


def braking_phase(wavenumber: float, params: SwimmerParams) -> np.ndarray:
    """(n-1,) joint phases [rad] pi - 2 pi k s_j of a wave of signed wavenumber k [1/m] (the
    braking gait's convention, also the gait generator's, control/_gait_kernel.py)."""
    return math.pi - 2.0 * math.pi * wavenumber * joint_positions(params)


@dataclass(frozen=True)
class Braking(Gait):
    """The braking maneuver's gait (beyond the thesis): phi_j = A(s_j) sin(omega t + pi -
    2 pi k s_j), amplitude splined through ``nodes`` [rad], signed ``wavenumber`` k [1/m]:
    k > 0 is the usual head-to-tail wave (k = 1/lambda), k < 0 a wave running from tail to
    head (reverse thrust), k = 0 every joint in phase."""

    name: ClassVar[str] = "braking"
    nodes: tuple[float, ...] = (0.05, 0.1, 0.2, 0.35, 0.5)
    wavenumber: float = -1.0
    spline_bc: str = "not-a-knot"

    def validate(self) -> None:
        _check_spline_amplitude(self)
        _check(self, "wavenumber", self.wavenumber, WAVENUMBER_RANGE, "1/m")

    def joint_sinusoids(self, params):
        amp = spline_profile(self.nodes, params, self.spline_bc)
        return amp, braking_phase(self.wavenumber, params), np.zeros_like(amp)


GAIT_FAMILIES: dict[str, type[Gait]] = {
    cls.name: cls for cls in (Serpenoid, Exponential, Fourier, FourierWave, Flapping, SplineAP,
                              SplineA, Acceleration, Braking)
}


def gait_from_dict(spec: dict, where: str = "gait") -> Gait:
    """Build a gait from plain data, e.g. ``{"gait": "spline", "period": 1, "nodes": [...]}``.

    Unknown families or fields are refused naming the valid ones; ``where`` prefixes messages.
    """
    if not isinstance(spec, dict):
        raise GaitParameterError(f"{where}: expected an object with a 'gait' key, got {spec!r}")
    data = dict(spec)
    family = data.pop("gait", None)
    if not isinstance(family, str) or family not in GAIT_FAMILIES:
        raise GaitParameterError(
            f"{where}: gait={family!r} is not one of {', '.join(GAIT_FAMILIES)}")
    cls = GAIT_FAMILIES[family]
    valid = [f.name for f in fields(cls)]
    unknown = sorted(set(data) - set(valid))
    if unknown:
        raise GaitParameterError(
            f"{where}: unknown field(s) {', '.join(unknown)} for gait {family!r}; "
            f"valid: {', '.join(valid)}")
    try:
        return cls(**data)
    except GaitParameterError as exc:
        raise GaitParameterError(f"{where}: {exc}") from None
    except TypeError as exc:
        raise GaitParameterError(f"{where}: {exc}") from None
