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

from swimmer_ros.errors import check_range
from swimmer_ros.physics.errors import GeometryParameterError

ACCEL_PERP_MODES = ("projected", "link_frame")
LATERAL_DRAG_MODES = ("center", "strip")
INERTIA_MODES = ("cylinder", "rod")


def _choice(name: str, value: str, allowed: tuple[str, ...]) -> None:
    if value not in allowed:
        raise GeometryParameterError(
            f"SwimmerParams: {name}={value!r} is not one of {', '.join(allowed)}")


@dataclass(frozen=True)
class SwimmerParams:
    """The swimmer and its fluid. Defaults reproduce the thesis swimmer (1 m, ~3.9 kg)."""

    n_links: int = 10                  # [-], >= 2
    link_length: float = 0.1           # L [m]
    major_diameter: float = 0.1        # D [m], parallel to the joint axes
    minor_diameter: float = 0.05       # [m], in-plane width
    fluid_density: float = 1000.0      # rho [kg/m^3]
    body_density: float = 1000.0       # [kg/m^3]; equal to rho: neutrally buoyant
    drag_coefficient: float = 2.0      # C_D, lateral pressure drag
    added_mass_coefficient: float = 1.0  # C_A, lateral added mass
    friction_coefficient: float = 0.03   # C_f, axial skin friction
    moment_coefficient: float = 1.0      # C_M, added-mass moment
    accel_perp: str = "projected"
    lateral_drag: str = "center"
    inertia: str = "cylinder"

    def __post_init__(self) -> None:
        owner = "SwimmerParams"
        if not isinstance(self.n_links, (int, np.integer)) or isinstance(self.n_links, bool):
            raise GeometryParameterError(f"{owner}: n_links={self.n_links!r} must be an integer")
        check_range(owner, "n_links", self.n_links, 2, 200, error=GeometryParameterError)
        for name, high in (("link_length", 10.0), ("major_diameter", 10.0), ("minor_diameter", 10.0),
                           ("fluid_density", 2.0e4), ("body_density", 2.0e4)):
            check_range(owner, name, getattr(self, name), 0.0, high, low_open=True,
                        error=GeometryParameterError)
        for name in ("drag_coefficient", "added_mass_coefficient", "friction_coefficient",
                     "moment_coefficient"):
            check_range(owner, name, getattr(self, name), 0.0, 100.0, error=GeometryParameterError)
        _choice("accel_perp", self.accel_perp, ACCEL_PERP_MODES)
        _choice("lateral_drag", self.lateral_drag, LATERAL_DRAG_MODES)
        _choice("inertia", self.inertia, INERTIA_MODES)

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
