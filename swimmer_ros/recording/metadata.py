"""The ``metadata.yaml`` that makes a directory a rosbag2 bag (``ros2 bag info/play``).

Written in rosbag2's version-9 layout: ``rosbag2_bagfile_information`` with the
relative file paths, start [ns since epoch], duration [ns], message counts per
topic and per file, and each topic's type, serialization format, offered QoS
profiles and type hash. The same mapping is stored inside every MCAP file as
the ``rosbag2`` metadata record, as rosbag2 does.
"""
from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from swimmer_ros.recording.errors import RecordingFileError
from swimmer_ros.recording.qos import QosProfile, parse_profiles

VERSION = 9
STORAGE_ID = "mcap"
METADATA_FILE = "metadata.yaml"
_ROOT = "rosbag2_bagfile_information"


@dataclass(frozen=True)
class TopicInfo:
    """A recorded topic: name, type ``pkg/msg/Type``, offered QoS (one per publisher), hash."""

    name: str
    type: str
    offered_qos: tuple[QosProfile, ...] = ()
    type_hash: str = ""
    serialization_format: str = "cdr"


@dataclass(frozen=True)
class FileStats:
    """One file of a bag: path relative to the bag, first/last log time [ns], message count."""

    path: str
    start_ns: int
    end_ns: int
    message_count: int


@dataclass(frozen=True)
class BagMetadata:
    """What ``metadata.yaml`` says about a bag."""

    relative_file_paths: tuple[str, ...]
    topics: tuple[TopicInfo, ...]
    message_counts: Mapping[str, int]
    start_ns: int
    duration_ns: int
    ros_distro: str = ""


def bag_metadata(topics: Sequence[TopicInfo], counts: Mapping[str, int],
                 files: Sequence[FileStats], *, ros_distro: str = "") -> dict[str, Any]:
    """The ``rosbag2_bagfile_information`` mapping of a bag made of ``files``."""
    used = [f for f in files if f.message_count]
    start = min((f.start_ns for f in used), default=0)
    end = max((f.end_ns for f in used), default=0)

    def file_entry(f: FileStats) -> dict[str, Any]:
        return {"path": f.path,
                "starting_time": {"nanoseconds_since_epoch": f.start_ns},
                "duration": {"nanoseconds": f.end_ns - f.start_ns},
                "message_count": f.message_count}

    return {
        "version": VERSION,
        "storage_identifier": STORAGE_ID,
        "relative_file_paths": [f.path for f in files],
        "duration": {"nanoseconds": end - start},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": sum(f.message_count for f in files),
        "topics_with_message_count": [
            {"topic_metadata": {"name": t.name, "type": t.type,
                                "serialization_format": t.serialization_format,
                                "offered_qos_profiles": [q.to_dict() for q in t.offered_qos],
                                "type_description_hash": t.type_hash},
             "message_count": counts.get(t.name, 0)}
            for t in topics],
        "compression_format": "",
        "compression_mode": "",
        "files": [file_entry(f) for f in files],
        "custom_data": None,
        "ros_distro": ros_distro,
    }


def dump_metadata(info: Mapping[str, Any]) -> str:
    """YAML text of bag metadata in its key order, block style, as rosbag2 writes it (the
    ``rosbag2`` record in each file holds the mapping without the root key)."""
    return yaml.safe_dump(dict(info), sort_keys=False, default_flow_style=False)


def write_metadata(directory: str | os.PathLike[str], info: Mapping[str, Any]) -> Path:
    """Write ``directory/metadata.yaml`` atomically (temporary file, then rename)."""
    path = Path(directory) / METADATA_FILE
    tmp = path.with_suffix(".yaml.tmp")
    tmp.write_text(dump_metadata({_ROOT: dict(info)}), encoding="utf-8")
    tmp.replace(path)
    return path


def _get(mapping: Any, key: str, where: str) -> Any:
    if not isinstance(mapping, Mapping) or key not in mapping:
        raise RecordingFileError(f"{where}: missing field {key!r}")
    return mapping[key]


def read_metadata(path: str | os.PathLike[str]) -> BagMetadata:
    """Parse a bag's ``metadata.yaml``; a bad file is refused naming the file and field."""
    path = Path(path)
    where = str(path)
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise RecordingFileError(f"{where}: cannot read bag metadata: {exc}") from None
    info = _get(doc, _ROOT, where)
    storage = _get(info, "storage_identifier", where)
    if storage != STORAGE_ID:
        raise RecordingFileError(
            f"{where}: storage_identifier is {storage!r}; only {STORAGE_ID!r} bags can be read")
    files = _get(info, "relative_file_paths", where)
    if not isinstance(files, list) or not all(isinstance(f, str) for f in files):
        raise RecordingFileError(f"{where}: relative_file_paths is not a list of file names")
    topics = []
    counts = {}
    for i, entry in enumerate(info.get("topics_with_message_count") or []):
        meta = _get(entry, "topic_metadata", f"{where}: topics_with_message_count[{i}]")
        name = _get(meta, "name", f"{where}: topics_with_message_count[{i}].topic_metadata")
        topic_where = f"{where}: topic {name}"
        topics.append(TopicInfo(
            name=name, type=_get(meta, "type", topic_where),
            offered_qos=tuple(parse_profiles(meta.get("offered_qos_profiles"),
                                             where=topic_where)),
            type_hash=meta.get("type_description_hash") or "",
            serialization_format=meta.get("serialization_format", "cdr")))
        counts[name] = int(entry.get("message_count", 0))
    try:
        start = int(info["starting_time"]["nanoseconds_since_epoch"])
        duration = int(info["duration"]["nanoseconds"])
    except (KeyError, TypeError, ValueError):
        raise RecordingFileError(f"{where}: starting_time or duration is missing or not an "
                                 f"integer number of nanoseconds") from None
    return BagMetadata(relative_file_paths=tuple(files), topics=tuple(topics),
                       message_counts=counts, start_ns=start, duration_ns=duration,
                       ros_distro=str(info.get("ros_distro") or ""))
