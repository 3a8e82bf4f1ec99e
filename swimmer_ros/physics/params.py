"""Swimmer geometry and fluid coefficients (thesis Ch. 2.1 and 2.3) as one validated parameter set.

Links are elliptical cylinders of length L with the major diameter D parallel to
the joint axes, so lateral flow sees D and the in-plane width is the minor
diameter. Where the thesis is ambiguous the most literal reading is the default
and the alternative is an option (see docs/physics.md):

- ``accel_perp``: "projected" (a_perp = center-of-mass acceleration projected on
  the link normal, as eq. 2.18 reads) or "link_frame" (a_perp = d/dt of the
  link-frame lateral velocity, which adds the -omega * v_parallel term);
- ``lateral_drag``: "center" (eq. 2.18 with the center-of-mass velocity) or
  "strip" (the same strip integral the drag moment of eq. 2.22 uses);
- ``inertia``: "cylinder" (solid elliptical cylinder, m (L^2/12 + b^2/16) with b
  the minor diameter) or "rod" (slender rod, m L^2/12);
- ``moment_coefficient`` C_M of eq. 2.22 is not given in the thesis; the default
  1 makes the added-mass moment equal to the strip-theory value with C_A = 1.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from swimmer_ros.params_spec import check_params, param
from swimmer_ros.physics.errors import GeometryParameterError

ACCEL_PERP_MODES = ("projected", "link_frame")
LATERAL_DRAG_MODES = ("center", "strip")
INERTIA_MODES = ("cylinder", "rod")


def _length(default: float, doc: str) -> object:
    return param(default, doc, "m", low=0.0, high=10.0, low_open=True)


def _density(default: float, doc: str) -> object:
    return param(default, doc, "kg/m^3", low=0.0, high=2.0e4, low_open=True)


def _coefficient(default: float, doc: str) -> object:
    return param(default, doc, low=0.0, high=100.0)


@dataclass(frozen=True)
class SwimmerParams:
    """The swimmer and its fluid. Defaults reproduce the thesis swimmer (1 m, ~3.9 kg); body
    density equal to the fluid's: neutrally buoyant."""

    n_links: int = param(10, "number of links", low=2, high=200)
    link_length: float = _length(0.1, "link length L")
    major_diameter: float = _length(0.1, "major diameter D, parallel to the joint axes")
    minor_diameter: float = _length(0.05, "minor diameter, the in-plane width")
    fluid_density: float = _density(1000.0, "fluid density rho")
    body_density: float = _density(1000.0, "body density")
    drag_coefficient: float = _coefficient(2.0, "lateral pressure drag coefficient C_D")
    added_mass_coefficient: float = _coefficient(1.0, "lateral added-mass coefficient C_A")
    friction_coefficient: float = _coefficient(0.03, "axial skin-friction coefficient C_f")
    moment_coefficient: float = _coefficient(1.0, "added-mass moment coefficient C_M")
    accel_perp: str = param("projected", "lateral acceleration model", choices=ACCEL_PERP_MODES)
    lateral_drag: str = param("center", "lateral drag model", choices=LATERAL_DRAG_MODES)
    inertia: str = param("cylinder", "link inertia model", choices=INERTIA_MODES)

    def __post_init__(self) -> None:
        check_params(self, GeometryParameterError)

    @property
    def n_joints(self) -> int:
        return self.n_links - 1

    @property
    def body_length(self) -> float:
        """[m]"""
        return self.n_links * self.link_length

    @property
    def link_mass(self) -> float:
        """[kg] elliptical cylinder."""
        return (self.body_density * math.pi * 0.25 * self.major_diameter * self.minor_diameter
                * self.link_length)

    @property
    def total_mass(self) -> float:
        """[kg]"""
        return self.n_links * self.link_mass

    @property
    def added_mass(self) -> float:
        """[kg] theoretical lateral added mass of one link: rho * pi * (D/2)^2 * L."""
        return self.fluid_density * math.pi * (0.5 * self.major_diameter) ** 2 * self.link_length

    @property
    def link_inertia(self) -> float:
        """[kg m^2] about the joint-axis direction through the link's center of mass."""
        rod = self.link_length ** 2 / 12.0
        if self.inertia == "rod":
            return self.link_mass * rod
        return self.link_mass * (rod + (0.5 * self.minor_diameter) ** 2 / 4.0)

    def as_kernel_array(self) -> np.ndarray:
        """The float64 vector the compiled kernel reads (layout in ``_kernel.P_*``)."""
        return np.array([
            self.link_length, self.link_mass, self.link_inertia, self.added_mass,
            self.fluid_density, self.major_diameter, self.drag_coefficient,
            self.added_mass_coefficient, self.friction_coefficient, self.moment_coefficient,
            float(ACCEL_PERP_MODES.index(self.accel_perp)),
            float(LATERAL_DRAG_MODES.index(self.lateral_drag)),
        ], dtype=np.float64)

    def replace(self, **changes: object) -> SwimmerParams:
        """A copy with some fields changed (validated again)."""
        values = {f.name: getattr(self, f.name) for f in fields(self)}
        unknown = set(changes) - set(values)
        if unknown:
            raise GeometryParameterError(
                f"SwimmerParams: unknown field(s) {sorted(unknown)}; valid: {sorted(values)}")
        values.update(changes)
        return SwimmerParams(**values)

    def without_fluid(self) -> SwimmerParams:
        """The same body in vacuum (every fluid coefficient zero)."""
        return self.replace(drag_coefficient=0.0, added_mass_coefficient=0.0,
                            friction_coefficient=0.0, moment_coefficient=0.0)
