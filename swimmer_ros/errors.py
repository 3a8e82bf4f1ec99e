"""The error bases every package shares, and the range check that names field, value and range.

Each package's own errors live in its ``errors.py`` (``physics``, ``gaits``, ``control``,
``optimizers``, ``gait_optimization``, ``recording``, ``nodes``) and subclass these.
"""
import numbers


class SwimmerError(Exception):
    """Base of every error swimmer_ros raises on purpose."""


class ParameterError(SwimmerError, ValueError):
    """A parameter set was given a value outside its allowed range."""


def number(value: object) -> str:
    """A number as people read it (``0.2``, ``1e+300``, ``3``; numpy scalars too, whose repr is
    ``np.float64(0.2)``); anything else as its repr."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return repr(value)
    if isinstance(value, numbers.Integral):
        return str(int(value))
    return repr(float(value))


def check_range(owner: str, name: str, value: float, low: float, high: float,
                unit: str = "", *, low_open: bool = False, high_open: bool = False,
                error: type[ParameterError] = ParameterError) -> None:
    """Raise ``error`` naming ``owner.name``, its value and the allowed range, unless low <= value <= high."""
    ok = value == value  # NaN fails
    ok = ok and (value > low if low_open else value >= low)
    ok = ok and (value < high if high_open else value <= high)
    if not ok:
        lo = "(" if low_open else "["
        hi = ")" if high_open else "]"
        u = f" {unit}" if unit else ""
        raise error(f"{owner}: {name}={number(value)}{u} is outside {lo}{low:g}, {high:g}{hi}{u}")
