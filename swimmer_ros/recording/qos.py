"""QoS profiles as rosbag2 stores them, and its rules for choosing recorder and player QoS.

A topic's ``offered_qos_profiles`` (one profile per publisher) is kept as YAML:
a string in the MCAP channel metadata, a list in ``metadata.yaml`` (version 9).
Policies are stored by name (``keep_last``, ``reliable``...), durations as
``{sec, nsec}``; version-8 files used the rmw enum integers, which are read too.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import yaml

from swimmer_ros.recording.errors import RecordingError, RecordingOptionError

# rmw enum value -> name, per policy (rmw/types.h); the names are rosbag2's v9 spelling.
_POLICIES: dict[str, dict[int, str]] = {
    "history": {0: "system_default", 1: "keep_last", 2: "keep_all", 3: "unknown"},
    "reliability": {0: "system_default", 1: "reliable", 2: "best_effort", 3: "unknown",
                    4: "best_available"},
    "durability": {0: "system_default", 1: "transient_local", 2: "volatile", 3: "unknown",
                   4: "best_available"},
    "liveliness": {0: "system_default", 1: "automatic", 2: "manual_by_node",
                   3: "manual_by_topic", 4: "unknown", 5: "best_available"},
}
_DURATIONS = ("deadline", "lifespan", "liveliness_lease_duration")
# Depth rosbag2 gives a player's publishers (rclcpp::QoS(10)).
DEFAULT_DEPTH = 10


@dataclass(frozen=True)
class QosProfile:
    """One QoS profile; policies by rosbag2 name, durations in [ns] (0 = rmw default)."""

    history: str = "keep_last"
    depth: int = DEFAULT_DEPTH
    reliability: str = "reliable"
    durability: str = "volatile"
    deadline_ns: int = 0
    lifespan_ns: int = 0
    liveliness: str = "system_default"
    liveliness_lease_duration_ns: int = 0
    avoid_ros_namespace_conventions: bool = False

    def __post_init__(self) -> None:
        for policy, names in _POLICIES.items():
            value = getattr(self, policy)
            if value not in names.values():
                raise RecordingOptionError(
                    f"QosProfile: {policy}={value!r} is not one of {sorted(names.values())}")
        if self.depth < 0:
            raise RecordingOptionError(f"QosProfile: depth={self.depth} is negative")
        for name in _DURATIONS:
            if getattr(self, f"{name}_ns") < 0:
                raise RecordingOptionError(f"QosProfile: {name}_ns is negative")

    def to_dict(self) -> dict[str, Any]:
        """The profile as rosbag2 (metadata version 9) writes it."""
        out: dict[str, Any] = {"history": self.history, "depth": self.depth,
                               "reliability": self.reliability, "durability": self.durability}
        for name in ("deadline", "lifespan"):
            out[name] = _to_sec_nsec(getattr(self, f"{name}_ns"))
        out["liveliness"] = self.liveliness
        out["liveliness_lease_duration"] = _to_sec_nsec(self.liveliness_lease_duration_ns)
        out["avoid_ros_namespace_conventions"] = self.avoid_ros_namespace_conventions
        return out

    @classmethod
    def from_dict(cls, item: Mapping[str, Any], *, where: str) -> QosProfile:
        """Parse one stored profile (v8 integers or v9 names); ``where`` names it in errors."""
        try:
            kwargs: dict[str, Any] = {
                policy: _policy_name(policy, item[policy]) for policy in _POLICIES}
            kwargs["depth"] = int(item["depth"])
            for name in _DURATIONS:
                kwargs[f"{name}_ns"] = int(item[name]["sec"]) * 1_000_000_000 + int(
                    item[name]["nsec"])
            kwargs["avoid_ros_namespace_conventions"] = bool(
                item["avoid_ros_namespace_conventions"])
            return cls(**kwargs)
        except (KeyError, TypeError, ValueError) as exc:
            raise RecordingError(f"{where}: bad QoS profile {dict(item)!r}: {exc!r}") from None


def _to_sec_nsec(ns: int) -> dict[str, int]:
    sec, nsec = divmod(ns, 1_000_000_000)
    return {"sec": sec, "nsec": nsec}


def _policy_name(policy: str, value: Any) -> str:
    names = _POLICIES[policy]
    if isinstance(value, int) and not isinstance(value, bool):
        return names.get(value, "unknown")
    return str(value).lower()


def dump_profiles(profiles: Sequence[QosProfile]) -> str:
    """YAML text of ``profiles``, as rosbag2 puts it in the ``offered_qos_profiles`` metadata."""
    return yaml.safe_dump([p.to_dict() for p in profiles], sort_keys=False,
                          default_flow_style=False)


def parse_profiles(stored: str | Sequence[Mapping[str, Any]] | None, *,
                   where: str) -> list[QosProfile]:
    """Profiles from their YAML text or already-parsed list (empty text: none)."""
    if not stored:
        return []
    items: Any = stored
    if isinstance(stored, str):
        try:
            items = yaml.safe_load(stored)
        except yaml.YAMLError as exc:
            raise RecordingError(f"{where}: offered_qos_profiles is not YAML: {exc}") from None
    if not items:
        return []
    if not isinstance(items, list) or not all(isinstance(i, Mapping) for i in items):
        raise RecordingError(f"{where}: offered_qos_profiles is not a list of profiles")
    return [QosProfile.from_dict(i, where=where) for i in items]


def request_profile(offers: Sequence[QosProfile], depth: int) -> QosProfile:
    """QoS a recorder subscribes with so it matches every publisher (rosbag2's rule).

    Reliable unless some publisher is best-effort, transient-local only if every one is;
    ``depth`` [messages] is the subscription's queue, sized to absorb bursts.
    """
    reliable = all(o.reliability == "reliable" for o in offers)
    latched = bool(offers) and all(o.durability == "transient_local" for o in offers)
    return QosProfile(depth=depth, reliability="reliable" if reliable else "best_effort",
                      durability="transient_local" if latched else "volatile")


def playback_profile(offers: Sequence[QosProfile]) -> QosProfile:
    """QoS a player publishes a topic with: the recorded offer when all publishers agreed.

    As rosbag2: the history is reset to keep-last 10; mixed offers fall back to the default.
    """
    if not offers:
        return QosProfile()
    first = offers[0]
    same = all((o.reliability, o.durability, o.deadline_ns, o.liveliness,
                o.liveliness_lease_duration_ns)
               == (first.reliability, first.durability, first.deadline_ns, first.liveliness,
                   first.liveliness_lease_duration_ns) for o in offers)
    if not same:
        return QosProfile()
    return replace(first, history="keep_last", depth=DEFAULT_DEPTH)
