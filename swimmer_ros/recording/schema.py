"""ROS 2 message definitions in the layout rosbag2 stores as MCAP schemas (``ros2msg``).

A schema holds the type's ``.msg`` text followed by every type it depends on,
depth first and each once (dependencies of one type in sorted order), each after
a line of 80 ``=`` and a line ``MSG: pkg/Type``. Definitions are looked up as
``<share>/<pkg>/msg/<Type>.msg`` in a list of share directories: by default
``<prefix>/share`` for every prefix of ``AMENT_PREFIX_PATH``. The type hash
(``RIHS01_...``) comes from the ``<Type>.json`` type description beside it.
"""
from __future__ import annotations

import json
import os
import re
from collections.abc import Sequence
from pathlib import Path

from swimmer_ros.recording.errors import DefinitionNotFoundError, RecordingError

SEPARATOR = "=" * 80
PRIMITIVE_TYPES = frozenset({
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16",
    "int32", "uint32", "int64", "uint64", "string", "wstring"})
_TYPE_NAME = re.compile(r"^([a-zA-Z][a-zA-Z0-9_]*)/(?:msg/)?([a-zA-Z][a-zA-Z0-9_]*)$")
# The field type at the start of a line ("std_msgs/Header" in "std_msgs/Header header").
_FIELD_TYPE = re.compile(r"(?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+")
_MAX_DEPTH = 50


def split_type_name(type_name: str) -> tuple[str, str]:
    """``("pkg", "Type")`` from ``pkg/msg/Type`` or ``pkg/Type``."""
    match = _TYPE_NAME.match(type_name)
    if match is None:
        raise RecordingError(
            f"message type {type_name!r} is not of the form pkg/msg/Type or pkg/Type")
    return match.group(1), match.group(2)


def normalise_type_name(type_name: str) -> str:
    """``pkg/msg/Type`` for ``pkg/Type`` or ``pkg/msg/Type``."""
    package, name = split_type_name(type_name)
    return f"{package}/msg/{name}"


def ament_share_dirs() -> tuple[Path, ...]:
    """``<prefix>/share`` for every prefix of ``AMENT_PREFIX_PATH`` (empty when unset)."""
    prefixes = os.environ.get("AMENT_PREFIX_PATH", "")
    return tuple(Path(p) / "share" for p in prefixes.split(os.pathsep) if p)


def _dependencies(text: str, package: str) -> list[str]:
    found: set[str] = set()
    for match in _FIELD_TYPE.finditer(text):
        field_type = match.group(1)
        if field_type in PRIMITIVE_TYPES:
            continue
        found.add(field_type if "/" in field_type else f"{package}/{field_type}")
    return sorted(found)


class MessageDefinitions:
    """Finds and caches message definitions in a list of share directories.

    :param share_dirs: directories holding ``<pkg>/msg/<Type>.msg``; default
        :func:`ament_share_dirs`.
    """

    def __init__(self, share_dirs: Sequence[str | os.PathLike[str]] | None = None) -> None:
        dirs = ament_share_dirs() if share_dirs is None else share_dirs
        self.share_dirs: tuple[Path, ...] = tuple(Path(d) for d in dirs)
        self._texts: dict[str, str] = {}

    def _find(self, type_name: str, suffix: str) -> Path | None:
        package, name = split_type_name(type_name)
        for share in self.share_dirs:
            path = share / package / "msg" / f"{name}{suffix}"
            if path.is_file():
                return path
        return None

    def _text(self, type_name: str) -> str:
        package, name = split_type_name(type_name)
        key = f"{package}/{name}"
        if key not in self._texts:
            path = self._find(type_name, ".msg")
            if path is None:
                places = ", ".join(str(d) for d in self.share_dirs) or "(no share directory)"
                raise DefinitionNotFoundError(
                    f"no definition of {type_name}: {package}/msg/{name}.msg is in none of "
                    f"{places}")
            self._texts[key] = path.read_text(encoding="utf-8")
        return self._texts[key]

    def definition(self, type_name: str) -> str:
        """The rosbag2 ``ros2msg`` schema text of ``type_name`` with its dependencies."""
        seen: set[str] = set()

        def append(name: str, depth: int) -> str:
            if depth > _MAX_DEPTH:
                raise RecordingError(f"definition of {type_name} nests deeper than {_MAX_DEPTH}")
            text = self._text(name)
            package, _ = split_type_name(name)
            for dependency in _dependencies(text, package):
                if dependency not in seen:
                    seen.add(dependency)
                    text += f"\n{SEPARATOR}\nMSG: {dependency}\n" + append(dependency, depth + 1)
            return text

        return append(type_name, 0)

    def type_hash(self, type_name: str) -> str:
        """The type's ``RIHS01_...`` hash from its type description, or ``""`` if there is none."""
        path = self._find(type_name, ".json")
        if path is None:
            return ""
        wanted = normalise_type_name(type_name)
        try:
            hashes = json.loads(path.read_text(encoding="utf-8"))["type_hashes"]
            return next((h["hash_string"] for h in hashes if h["type_name"] == wanted), "")
        except (ValueError, KeyError, TypeError):
            return ""
