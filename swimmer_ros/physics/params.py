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

Beyond the thesis, link length, both diameters and the body density may differ from link to
link: each is one value for every link (the thesis body) or a tuple of ``n_links`` values,
head first. The per-link arrays (``link_lengths``, ``link_masses``, ...) are what the kernel
reads either way.
"""
from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, fields

import numpy as np

from swimmer_ros.errors import GeometryParameterError, check_range

ACCEL_PERP_MODES = ("projected", "link_frame")
LATERAL_DRAG_MODES = ("center", "strip")
INERTIA_MODES = ("cylinder", "rod")


def _choice(name: str, value: str, allowed: tuple[str, ...]) -> None:
    if value not in allowed:
        raise GeometryParameterError(
            f"SwimmerParams: {name}={value!r} is not one of {', '.join(allowed)}")


PER_LINK_FIELDS = ("link_length", "major_diameter", "minor_diameter", "body_density")
"""Fields given as one value for every link or as a tuple of ``n_links`` values."""
_RANGES = {"link_length": (10.0, "m"), "major_diameter": (10.0, "m"),
           "minor_diameter": (10.0, "m"), "fluid_density": (2.0e4, "kg/m^3"),
           "body_density": (2.0e4, "kg/m^3")}   # each in (0, high]


@dataclass(frozen=True)
class SwimmerParams:
    """The swimmer and its fluid. Defaults reproduce the thesis swimmer (1 m, ~3.9 kg)."""

    n_links: int = 10                  # [-], >= 2
    link_length: float | tuple[float, ...] = 0.1       # L [m]
    major_diameter: float | tuple[float, ...] = 0.1    # D [m], parallel to the joint axes
    minor_diameter: float | tuple[float, ...] = 0.05   # [m], in-plane width
    fluid_density: float = 1000.0      # rho [kg/m^3]
    body_density: float | tuple[float, ...] = 1000.0   # [kg/m^3]; equal to rho: neutrally buoyant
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
        for name in PER_LINK_FIELDS:
            self._per_link(name)
        for name, (high, unit) in _RANGES.items():
            values = getattr(self, name)
            for k, value in enumerate(values if isinstance(values, tuple) else (values,)):
                label = f"{name}[{k}]" if isinstance(values, tuple) else name
                check_range(owner, label, value, 0.0, high, unit, low_open=True,
                            error=GeometryParameterError)
        for name in ("drag_coefficient", "added_mass_coefficient", "friction_coefficient",
                     "moment_coefficient"):
            check_range(owner, name, getattr(self, name), 0.0, 100.0, error=GeometryParameterError)
        _choice("accel_perp", self.accel_perp, ACCEL_PERP_MODES)
        _choice("lateral_drag", self.lateral_drag, LATERAL_DRAG_MODES)
        _choice("inertia", self.inertia, INERTIA_MODES)

    def _per_link(self, name: str) -> None:
        """A list or array becomes a tuple of n_links floats (a frozen field must hash)."""
        value = getattr(self, name)
        if isinstance(value, (list, tuple, np.ndarray)):
            value = tuple(float(v) for v in value)
            if len(value) != self.n_links:
                raise GeometryParameterError(
                    f"SwimmerParams: {name} has {len(value)} values but n_links={self.n_links}")
            object.__setattr__(self, name, value)
        elif not isinstance(value, numbers.Real) or isinstance(value, bool):
            raise GeometryParameterError(
                f"SwimmerParams: {name}={value!r} must be a number or {self.n_links} numbers")

    def _links(self, name: str) -> np.ndarray:
        return np.broadcast_to(np.asarray(getattr(self, name), dtype=np.float64),
                               (self.n_links,)).copy()

    @property
    def n_joints(self) -> int:
        return self.n_links - 1

    @property
    def link_lengths(self) -> np.ndarray:
        """(n,) [m]"""
        return self._links("link_length")

    @property
    def major_diameters(self) -> np.ndarray:
        """(n,) [m]"""
        return self._links("major_diameter")

    @property
    def minor_diameters(self) -> np.ndarray:
        """(n,) [m]"""
        return self._links("minor_diameter")

    @property
    def body_length(self) -> float:
        """[m]"""
        return math.fsum(self.link_lengths)

    @property
    def mean_link_length(self) -> float:
        """[m] the body length over the link count: the solvers' length scale."""
        return self.body_length / self.n_links

    @property
    def link_masses(self) -> np.ndarray:
        """(n,) [kg] elliptical cylinders."""
        return (self._links("body_density") * math.pi * 0.25 * self.major_diameters
                * self.minor_diameters * self.link_lengths)

    @property
    def total_mass(self) -> float:
        """[kg]"""
        return math.fsum(self.link_masses)

    @property
    def added_masses(self) -> np.ndarray:
        """(n,) [kg] theoretical lateral added mass of each link: rho * pi * (D/2)^2 * L."""
        return self.fluid_density * math.pi * (0.5 * self.major_diameters) ** 2 * self.link_lengths

    @property
    def link_inertias(self) -> np.ndarray:
        """(n,) [kg m^2] about the joint-axis direction through each link's center of mass."""
        rod = self.link_lengths ** 2 / 12.0
        if self.inertia == "rod":
            return self.link_masses * rod
        return self.link_masses * (rod + (0.5 * self.minor_diameters) ** 2 / 4.0)

    def as_kernel_array(self) -> np.ndarray:
        """The float64 vector the compiled kernel reads: the scalars ``_kernel.P_*``, then
        ``_kernel.N_LINK_ARRAYS`` blocks of n per-link values (layout in ``_kernel.LINK_*``)."""
        head = [self.mean_link_length, self.fluid_density, self.drag_coefficient,
                self.added_mass_coefficient, self.friction_coefficient, self.moment_coefficient,
                float(ACCEL_PERP_MODES.index(self.accel_perp)),
                float(LATERAL_DRAG_MODES.index(self.lateral_drag))]
        return np.concatenate([np.array(head, dtype=np.float64), self.link_lengths,
                               self.link_masses, self.link_inertias, self.added_masses,
                               self.major_diameters])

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
