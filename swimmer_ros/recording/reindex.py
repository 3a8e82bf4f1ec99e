"""Make a recording that a killed recorder left behind whole again, as ``ros2 bag reindex``.

A file cut short has no summary, no indexes and no footer, and its bag no
``metadata.yaml``: indexed readers (rosbags, mcap's ``SeekingReader``,
Foxglove) refuse it. Each such file is rewritten from its completed chunks
(:class:`RecordingReader` with ``recover=True``): the schemas as stored, the
channels with their offered QoS and type hash, every message with its log and
publish times and sequence number; then the summary, the indexes and the
``rosbag2`` record. The new file is written beside the old one and renamed over
it only when complete, so an interrupted reindex loses nothing. Files that are
complete are left as they are. Last, ``metadata.yaml`` is written from every
file of the bag.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from mcap.well_known import SchemaEncoding

from swimmer_ros.recording.errors import RecordingFileError
from swimmer_ros.recording.metadata import (
    FileStats,
    TopicInfo,
    bag_metadata,
    write_metadata,
)
from swimmer_ros.recording.reader import RecordingReader, mcap_files
from swimmer_ros.recording.writer import DEFAULT_CHUNK_SIZE, McapWriter


@dataclass(frozen=True)
class ReindexedFile:
    """One file of a reindexed recording: its message count and size [B] before and after."""

    path: Path
    message_count: int
    rewritten: bool
    size_before: int
    size_after: int


def reindex(source: str | os.PathLike[str], *, compression: str = "zstd",
            chunk_size: int | None = DEFAULT_CHUNK_SIZE) -> list[ReindexedFile]:
    """Rewrite every file cut short in ``source`` (a bag directory or one ``.mcap`` file) and,
    for a directory, write its ``metadata.yaml``.

    :param compression: chunk compression of rewritten files, as :class:`McapWriter`.
    :param chunk_size: chunk size of rewritten files [B], as :class:`McapWriter`.
    :raises RecordingFileError: no such path, no ``.mcap`` file, or a file that is not MCAP.
    """
    path = Path(source)
    if path.is_dir():
        files = mcap_files(path)
        if not files:
            raise RecordingFileError(f"{path}: directory holds no .mcap file to reindex")
    elif path.is_file():
        files = [path]
    else:
        raise RecordingFileError(f"{path}: no such file or directory")
    done = [_reindex_file(f, compression, chunk_size) for f in files]
    if path.is_dir():
        _write_bag_metadata(path, files)
    return done


def _reindex_file(path: Path, compression: str, chunk_size: int | None) -> ReindexedFile:
    size = path.stat().st_size
    with RecordingReader(path, recover=True) as old:
        if not old.recovered:
            return ReindexedFile(path, old.message_count, False, size, size)
        [stored] = old.files
        tmp = path.with_name(f".{path.name}.reindex")
        tmp.unlink(missing_ok=True)
        try:
            with McapWriter(tmp, compression=compression, chunk_size=chunk_size) as new:
                for channel in stored.channels.values():
                    schema = stored.schemas[channel.schema_id]
                    if schema.encoding != SchemaEncoding.ROS2:
                        raise RecordingFileError(
                            f"{path}: topic {channel.topic} has schema encoding "
                            f"{schema.encoding!r}; only ros2msg schemas can be rewritten")
                    info = old.topics[channel.topic]
                    new.add_topic(info.name, info.type, offered_qos=info.offered_qos,
                                  type_hash=info.type_hash,
                                  definition=schema.data.decode("utf-8"))
                for m in old.messages():
                    new.write(m.topic, m.data, m.log_time_ns, m.publish_time_ns, m.sequence)
                count = new.message_count
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise
    tmp.replace(path)
    return ReindexedFile(path, count, True, size, path.stat().st_size)


def _write_bag_metadata(directory: Path, files: list[Path]) -> None:
    topics: dict[str, TopicInfo] = {}
    counts: dict[str, int] = {}
    stats = []
    distro = ""
    for path in files:
        with RecordingReader(path) as reader:  # indexed now: refused if not
            for name, info in reader.topics.items():
                topics.setdefault(name, info)
            for name, n in reader.message_counts.items():
                counts[name] = counts.get(name, 0) + n
            stats.append(FileStats(path.name, reader.start_ns, reader.end_ns,
                                   reader.message_count))
            distro = distro or reader.ros_distro
    write_metadata(directory, bag_metadata(list(topics.values()), counts, stats,
                                           ros_distro=distro))
