"""ROS 2 message definitions in the layout rosbag2 stores as MCAP schemas (``ros2msg``).

A schema holds the type's ``.msg`` text followed by every type it depends on,
depth first and each once (dependencies of one type in sorted order), each after
a line of 80 ``=`` and a line ``MSG: pkg/Type``. Definitions are looked up as
``<share>/<pkg>/msg/<Type>.msg`` in a list of share directories: by default
``<prefix>/share`` for every prefix of ``AMENT_PREFIX_PATH``.

The ``.msg`` files are parsed by rosbags (``get_types_from_msg``), which also
gives the type hash (``RIHS01_...``, ``Typestore.hash_rihs01``). The schema
text itself is not rosbags' ``generate_msgdef(..., ros_version=2)``: that drops
the comments and orders dependencies by first use, where rosbag2 stores each
``.msg`` file verbatim with its dependencies sorted.
"""
from __future__ import annotations

import os
import re
from collections.abc import Sequence
from pathlib import Path

from rosbags.interfaces import Nodetype
from rosbags.typesys import Stores, TypesysError, get_types_from_msg, get_typestore

from swimmer_ros.recording.errors import DefinitionNotFoundError, RecordingError

SEPARATOR = "=" * 80
_TYPE_NAME = re.compile(r"^([a-zA-Z][a-zA-Z0-9_]*)/(?:msg/)?([a-zA-Z][a-zA-Z0-9_]*)$")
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


class MessageDefinitions:
    """Finds and caches message definitions in a list of share directories.

    :param share_dirs: directories holding ``<pkg>/msg/<Type>.msg``; default
        :func:`ament_share_dirs`.
    """

    def __init__(self, share_dirs: Sequence[str | os.PathLike[str]] | None = None) -> None:
        dirs = ament_share_dirs() if share_dirs is None else share_dirs
        self.share_dirs: tuple[Path, ...] = tuple(Path(d) for d in dirs)
        self._texts: dict[str, str] = {}
        self._parsed: dict = {}  # rosbags' Typesdict: type name -> (constants, fields)
        self._hashes: dict[str, str] = {}

    def _find(self, type_name: str) -> Path | None:
        package, name = split_type_name(type_name)
        for share in self.share_dirs:
            path = share / package / "msg" / f"{name}.msg"
            if path.is_file():
                return path
        return None

    def _fields(self, type_name: str) -> list:
        """The parsed fields of ``type_name`` (rosbags' parse tree), its ``.msg`` read once."""
        key = normalise_type_name(type_name)
        if key not in self._parsed:
            text = self._text(type_name)
            try:
                self._parsed.update(get_types_from_msg(text, key))
            except TypesysError as exc:
                raise RecordingError(f"definition of {type_name} cannot be parsed: {exc}") from None
        return self._parsed[key][1]

    def _dependencies(self, type_name: str) -> list[str]:
        """The message types the fields of ``type_name`` use, as ``pkg/Type``, sorted."""
        found = set()
        for _, (node, detail) in self._fields(type_name):
            if node in (Nodetype.ARRAY, Nodetype.SEQUENCE):
                node, detail = detail[0]
            if node == Nodetype.NAME:
                package, name = split_type_name(detail)
                found.add(f"{package}/{name}")
        return sorted(found)

    def _text(self, type_name: str) -> str:
        package, name = split_type_name(type_name)
        key = f"{package}/{name}"
        if key not in self._texts:
            path = self._find(type_name)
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
            for dependency in self._dependencies(name):
                if dependency not in seen:
                    seen.add(dependency)
                    text += f"\n{SEPARATOR}\nMSG: {dependency}\n" + append(dependency, depth + 1)
            return text

        return append(type_name, 0)

    def type_hash(self, type_name: str) -> str:
        """The type's ``RIHS01_...`` hash, computed from its definition and its dependencies'."""
        key = normalise_type_name(type_name)
        if key not in self._hashes:
            self.definition(type_name)  # parses the type and every dependency
            store = get_typestore(Stores.EMPTY)
            store.register(self._parsed)
            self._hashes[key] = store.hash_rihs01(key)
        return self._hashes[key]
