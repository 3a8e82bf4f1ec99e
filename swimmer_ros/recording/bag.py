"""A rosbag2 bag directory: MCAP files split by size or duration, plus ``metadata.yaml``.

Files are named ``<dir>/<dir name>_<index>.mcap`` as ``ros2 bag record`` names
them; ``metadata.yaml`` is written when the bag is closed. A file is closed and
the next one opened, with every topic registered again, before a message that
finds the current file at ``max_file_size`` bytes or ``max_file_duration_ns``
past the file's first message.
"""
from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from types import TracebackType
from typing import TYPE_CHECKING

from swimmer_ros.recording.errors import RecordingFileError, RecordingOptionError
from swimmer_ros.recording.metadata import (
    FileStats,
    TopicInfo,
    bag_metadata,
    write_metadata,
)
from swimmer_ros.recording.qos import QosProfile
from swimmer_ros.recording.schema import MessageDefinitions
from swimmer_ros.recording.writer import (
    DEFAULT_CHUNK_SIZE,
    McapWriter,
    check_writer_options,
)

if TYPE_CHECKING:
    from typing import Self

MIN_FILE_SIZE = 1024  # [B], as rosbag2's MCAP storage


class BagWriter:
    """Write a new bag directory.

    :param directory: created; refused if it exists already.
    :param max_file_size: split when a file reaches this size [B]; ``None``: never.
    :param max_file_duration_ns: split when a file spans this much log time [ns]; ``None``: never.
    :param compression: chunk compression, as :class:`McapWriter`.
    :param chunk_size: chunk size [B], as :class:`McapWriter`.
    :param definitions: where message definitions are looked up.
    :param ros_distro: stored in the metadata.
    """

    def __init__(self, directory: str | os.PathLike[str], *, max_file_size: int | None = None,
                 max_file_duration_ns: int | None = None, compression: str = "zstd",
                 chunk_size: int | None = DEFAULT_CHUNK_SIZE,
                 definitions: MessageDefinitions | None = None, ros_distro: str = "") -> None:
        check_writer_options(compression, chunk_size)
        if max_file_size is not None and max_file_size < MIN_FILE_SIZE:
            raise RecordingOptionError(
                f"max_file_size={max_file_size} B is below the minimum {MIN_FILE_SIZE} B")
        if max_file_duration_ns is not None and max_file_duration_ns <= 0:
            raise RecordingOptionError(
                f"max_file_duration_ns={max_file_duration_ns} ns must be positive")
        self.directory = Path(directory)
        if self.directory.exists():
            raise RecordingFileError(f"{self.directory}: exists already, not overwriting")
        try:
            self.directory.mkdir(parents=True)
        except OSError as exc:
            raise RecordingFileError(f"{self.directory}: cannot create bag directory: "
                                     f"{exc.strerror}") from None
        self._max_size = max_file_size
        self._max_duration = max_file_duration_ns
        self.definitions = definitions if definitions is not None else MessageDefinitions()
        self._options = {"compression": compression, "chunk_size": chunk_size,
                         "definitions": self.definitions, "ros_distro": ros_distro}
        self._ros_distro = ros_distro
        self.topics: dict[str, TopicInfo] = {}
        self.message_counts: dict[str, int] = {}
        self._done: list[FileStats] = []
        self._file = self._open_file()
        self._closed = False

    def __enter__(self) -> Self:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    @property
    def files(self) -> list[Path]:
        """Every MCAP file of the bag so far, the open one last."""
        return [self.directory / f.path for f in self._done] + [Path(self._file.name)]

    @property
    def message_count(self) -> int:
        """Messages written so far."""
        return sum(self.message_counts.values())

    def _open_file(self) -> McapWriter:
        index = len(self._done)
        path = self.directory / f"{self.directory.name}_{index}.mcap"
        return McapWriter(path, **self._options)

    def add_topic(self, name: str, type_name: str, *, offered_qos: Sequence[QosProfile] = (),
                  type_hash: str | None = None) -> TopicInfo:
        """Register a topic (see :meth:`McapWriter.add_topic`)."""
        info = self._file.add_topic(name, type_name, offered_qos=offered_qos,
                                    type_hash=type_hash)
        self.topics[name] = info
        self.message_counts.setdefault(name, 0)
        return info

    def write(self, topic: str, data: bytes, log_time_ns: int, publish_time_ns: int | None = None,
              sequence: int = 0) -> None:
        """Append one message (see :meth:`McapWriter.write`), first splitting if due."""
        current = self._file
        if current.message_count and (
                (self._max_size is not None and current.size_bytes >= self._max_size)
                or (self._max_duration is not None and current.start_ns is not None
                    and log_time_ns - current.start_ns >= self._max_duration)):
            self._split()
        self._file.write(topic, data, log_time_ns, publish_time_ns, sequence)
        self.message_counts[topic] += 1

    def _split(self) -> None:
        old = self._file
        old.close()
        self._done.append(old.stats(Path(old.name).name))
        self._file = self._open_file()
        for info in self.topics.values():
            self._file.add_topic(info.name, info.type, offered_qos=info.offered_qos,
                                 type_hash=info.type_hash)

    def flush(self) -> None:
        """Close the open chunk and flush the current file."""
        self._file.flush()

    def close(self) -> None:
        """Finish the current file and write ``metadata.yaml`` (idempotent)."""
        if self._closed:
            return
        self._closed = True
        self._file.close()
        files = self._done + [self._file.stats(Path(self._file.name).name)]
        write_metadata(self.directory, bag_metadata(
            list(self.topics.values()), self.message_counts, files, ros_distro=self._ros_distro))
