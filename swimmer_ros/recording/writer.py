"""One MCAP file written exactly as rosbag2's MCAP storage writes it.

Profile ``ros2``; one schema per type named ``pkg/msg/Type`` (encoding
``ros2msg``, the definition with its dependencies); message encoding ``cdr``;
channel metadata ``offered_qos_profiles`` (YAML) and ``topic_type_hash``; a
``rosbag2`` metadata record at the end. The writer is given every timestamp,
so it runs as well on a ``BytesIO`` as on a file.

Order: the messages of one chunk are written in log-time order, whatever order
they were handed over in (a recorder takes topics one queue at a time), so a
reader without the index (a file cut short, a streaming reader) meets them in
time order too.

Crash safety: a chunk is closed, and the stream flushed, once it holds
``chunk_size`` bytes or on :meth:`McapWriter.flush`; a writer killed at any
moment leaves every closed chunk readable (``RecordingReader(recover=True)``).
"""
from __future__ import annotations

import os
import sys
from collections.abc import Sequence
from pathlib import Path
from types import TracebackType
from typing import TYPE_CHECKING, BinaryIO

from mcap.well_known import MessageEncoding, Profile, SchemaEncoding
from mcap.writer import CompressionType, Writer

from swimmer_ros import __version__
from swimmer_ros.recording.errors import (
    RecordingError,
    RecordingFileError,
    RecordingOptionError,
)
from swimmer_ros.recording.metadata import FileStats, TopicInfo, bag_metadata, dump_metadata
from swimmer_ros.recording.qos import QosProfile, dump_profiles
from swimmer_ros.recording.schema import MessageDefinitions, normalise_type_name

if TYPE_CHECKING:
    from typing import Self

COMPRESSIONS = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4,
                "none": CompressionType.NONE}
DEFAULT_CHUNK_SIZE = 1 << 20
LIBRARY = f"swimmer_ros-{__version__}"
# Bytes of a Message record besides its data: opcode, length, channel, sequence, two times.
_MESSAGE_OVERHEAD = 1 + 8 + 2 + 4 + 8 + 8
# log time, arrival number, channel, publish time, sequence, data: a message not yet written.
_Pending = tuple[int, int, int, int, int, bytes]


def check_writer_options(compression: str, chunk_size: int | None) -> None:
    """Refuse an unknown compression or a chunk size below 1 byte, naming the valid values."""
    if compression not in COMPRESSIONS:
        raise RecordingOptionError(
            f"compression={compression!r} is not one of {sorted(COMPRESSIONS)}")
    if chunk_size is not None and chunk_size < 1:
        raise RecordingOptionError(f"chunk_size={chunk_size} B must be at least 1 B (or None)")


class McapWriter:
    """Write one rosbag2-layout MCAP file to a new path or to a binary stream.

    :param output: path of a file to create (never overwritten) or a writable,
        seekable binary stream (left open).
    :param compression: chunk compression, one of ``zstd``, ``lz4``, ``none``.
    :param chunk_size: uncompressed chunk size [B] at which a chunk is closed;
        ``None`` writes messages unchunked (held, and sorted, until :meth:`flush`).
    :param definitions: where message definitions are looked up.
    :param ros_distro: stored in the ``rosbag2`` metadata record.
    """

    def __init__(self, output: str | os.PathLike[str] | BinaryIO, *, compression: str = "zstd",
                 chunk_size: int | None = DEFAULT_CHUNK_SIZE,
                 definitions: MessageDefinitions | None = None, ros_distro: str = "") -> None:
        check_writer_options(compression, chunk_size)
        self.name = str(output) if isinstance(output, (str, os.PathLike)) else "<stream>"
        if isinstance(output, (str, os.PathLike)):
            try:
                self._stream: BinaryIO = open(output, "xb")
            except OSError as exc:
                raise RecordingFileError(f"{output}: cannot create recording: "
                                         f"{exc.strerror}") from None
            self._owns_stream = True
        else:
            self._stream = output
            self._owns_stream = False
        self._chunk_size = chunk_size
        self._definitions = definitions if definitions is not None else MessageDefinitions()
        self._ros_distro = ros_distro
        # Chunks are closed here, never by the mcap writer itself: sorting a chunk by log
        # time needs all of its messages before the first is written (see _pending).
        self._mcap = Writer(self._stream, chunk_size=sys.maxsize,
                            compression=COMPRESSIONS[compression],
                            use_chunking=chunk_size is not None)
        self._mcap.start(profile=Profile.ROS2, library=LIBRARY)
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self.topics: dict[str, TopicInfo] = {}
        self.message_counts: dict[str, int] = {}
        self.start_ns: int | None = None
        self.end_ns: int | None = None
        self._pending: list[_Pending] = []  # the open chunk, in arrival order
        self._pending_bytes = 0  # its uncompressed size [B]
        self._closed = False

    def __enter__(self) -> Self:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    @property
    def message_count(self) -> int:
        """Messages written so far."""
        return sum(self.message_counts.values())

    @property
    def size_bytes(self) -> int:
        """Bytes written to the stream plus the (uncompressed) open chunk [B]."""
        return self._stream.tell() + self._pending_bytes

    def add_topic(self, name: str, type_name: str, *, offered_qos: Sequence[QosProfile] = (),
                  type_hash: str | None = None, definition: str | None = None) -> TopicInfo:
        """Register topic ``name`` of ``type_name`` before writing to it.

        :param offered_qos: the QoS of each publisher, stored for playback.
        :param type_hash: ``RIHS01_...``; default: computed from the definitions.
        :param definition: the ``ros2msg`` schema text; default: looked up in ``definitions``.
        :raises DefinitionNotFoundError: no ``.msg`` definition for the type.
        """
        self._check_open()
        type_name = normalise_type_name(type_name)
        if name in self.topics:
            if self.topics[name].type != type_name:
                raise RecordingError(f"topic {name} is already recorded as "
                                     f"{self.topics[name].type}, not {type_name}")
            return self.topics[name]
        if type_name not in self._schemas:
            text = definition if definition is not None else self._definitions.definition(
                type_name)
            self._schemas[type_name] = self._mcap.register_schema(
                type_name, SchemaEncoding.ROS2, text.encode("utf-8"))
        if type_hash is None:
            type_hash = self._definitions.type_hash(type_name)
        info = TopicInfo(name=name, type=type_name, offered_qos=tuple(offered_qos),
                         type_hash=type_hash)
        self._channels[name] = self._mcap.register_channel(
            name, MessageEncoding.CDR, self._schemas[type_name],
            {"offered_qos_profiles": dump_profiles(info.offered_qos),
             "topic_type_hash": type_hash})
        self.topics[name] = info
        self.message_counts[name] = 0
        return info

    def write(self, topic: str, data: bytes, log_time_ns: int, publish_time_ns: int | None = None,
              sequence: int = 0) -> None:
        """Append one CDR message to the open chunk.

        :param log_time_ns: receive time [ns since epoch, or the clock recorded].
        :param publish_time_ns: send time [ns]; default ``log_time_ns``.
        :param sequence: publisher's sequence number (stored modulo 2**32).
        """
        self._check_open()
        channel = self._channels.get(topic)
        if channel is None:
            raise RecordingError(f"topic {topic} was not added before writing to it")
        if log_time_ns < 0:
            raise RecordingError(f"topic {topic}: log time {log_time_ns} ns is negative")
        self._pending.append((log_time_ns, len(self._pending), channel,
                              log_time_ns if publish_time_ns is None else publish_time_ns,
                              sequence & 0xFFFFFFFF, data))
        self._pending_bytes += _MESSAGE_OVERHEAD + len(data)
        self.message_counts[topic] += 1
        self.start_ns = log_time_ns if self.start_ns is None else min(self.start_ns, log_time_ns)
        self.end_ns = log_time_ns if self.end_ns is None else max(self.end_ns, log_time_ns)
        if self._chunk_size is not None and self._pending_bytes >= self._chunk_size:
            self.flush()

    def flush(self) -> None:
        """Write the open chunk (if it holds messages) in log-time order and flush the stream."""
        self._check_open()
        self._write_pending()

    def _write_pending(self) -> None:
        self._pending.sort()  # by log time, then arrival: equal times keep their order
        for log_time, _, channel, publish_time, sequence, data in self._pending:
            self._mcap.add_message(channel, log_time=log_time, data=data,
                                   publish_time=publish_time, sequence=sequence)
        self._pending.clear()
        self._pending_bytes = 0
        self._mcap.flush()

    def stats(self, relative_path: str) -> FileStats:
        """This file's entry in the bag's ``metadata.yaml``."""
        return FileStats(path=relative_path, start_ns=self.start_ns or 0,
                         end_ns=self.end_ns or 0, message_count=self.message_count)

    def close(self) -> None:
        """Write the summary and footer (idempotent); closes the file if this writer opened it."""
        if self._closed:
            return
        self._closed = True
        try:
            self._write_pending()
            info = bag_metadata(list(self.topics.values()), self.message_counts,
                                [self.stats(Path(self.name).name)], ros_distro=self._ros_distro)
            self._mcap.add_metadata("rosbag2", {"serialized_metadata": dump_metadata(info)})
            self._mcap.finish()
            self._stream.flush()
        finally:
            if self._owns_stream:
                self._stream.close()

    def _check_open(self) -> None:
        if self._closed:
            raise RecordingError(f"{self.name}: recording is already closed")
