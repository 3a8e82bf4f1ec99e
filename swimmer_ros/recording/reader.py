"""Read recordings back: one MCAP file, a stream, or a bag directory of split files.

Every file is checked when it is opened: a missing path, an empty file, a file
that is not MCAP or not of the ``ros2`` profile, a corrupt summary, and a file
cut short (no footer, as a killed recorder leaves it) are refused with a
:class:`RecordingFileError` naming the file. With ``recover=True`` a file cut
short is read by scanning it record by record (mcap's ``StreamReader`` with CRC
checks): every chunk that was completely written and passes its CRC is read,
everything from the first incomplete or damaged record on is ignored. Files are
only ever opened for reading.
"""
from __future__ import annotations

import io
import os
import re
import struct
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import TYPE_CHECKING, BinaryIO

import yaml
import zstandard
from mcap.exceptions import McapError
from mcap.opcode import Opcode
from mcap.reader import SeekingReader
from mcap.records import Channel, Header, Message, Schema
from mcap.stream_reader import StreamReader

from swimmer_ros.recording.errors import (
    RecordingError,
    RecordingFileError,
    TruncatedRecordingError,
)
from swimmer_ros.recording.metadata import METADATA_FILE, TopicInfo, read_metadata
from swimmer_ros.recording.qos import parse_profiles

if TYPE_CHECKING:
    from typing import Self

MAGIC = b"\x89MCAP0\r\n"
_FOOTER_SIZE = 1 + 8 + 20  # opcode, length, summary start, summary offset start, crc
# What malformed bytes make the mcap package (and its decompressors) raise.
_DECODE_ERRORS = (McapError, struct.error, ValueError, EOFError, KeyError, IndexError,
                  RuntimeError, zstandard.ZstdError)


@dataclass(frozen=True)
class RecordedMessage:
    """One recorded message: CDR ``data`` of ``type`` on ``topic``, times [ns]."""

    topic: str
    type: str
    data: bytes
    log_time_ns: int
    publish_time_ns: int
    sequence: int


class _McapFile:
    """One MCAP file: validated on opening, read via its summary or, recovering, by a scan."""

    def __init__(self, stream: BinaryIO, name: str, *, recover: bool) -> None:
        self.name = name
        self._stream = stream
        self.size = stream.seek(0, io.SEEK_END)
        self._check_start()
        self.schemas: dict[int, Schema] = {}
        self.channels: dict[int, Channel] = {}
        self.counts: dict[int, int] = {}
        self.start_ns: int | None = None
        self.end_ns: int | None = None
        self.ros_distro = ""
        self.recovered = not self._has_footer()
        if self.recovered and not recover:
            raise TruncatedRecordingError(
                f"{name}: recording is truncated ({self.size} B, no MCAP footer; its writer "
                f"was probably killed); use --recover (recover=True) to read its completed chunks")
        try:
            if self.recovered:
                self._scan()
            else:
                self._read_summary()
        except _DECODE_ERRORS as exc:
            raise RecordingFileError(f"{name}: corrupt MCAP file: {exc!r}") from None
        for channel in self.channels.values():
            if channel.message_encoding != "cdr":
                raise RecordingFileError(f"{name}: topic {channel.topic} has message encoding "
                                         f"{channel.message_encoding!r}, not cdr")
            if channel.schema_id not in self.schemas:
                raise RecordingFileError(f"{name}: topic {channel.topic} has no schema")

    def _check_start(self) -> None:
        if self.size == 0:
            raise RecordingFileError(f"{self.name}: file is empty (0 B), not an MCAP recording")
        self._stream.seek(0)
        start = self._stream.read(len(MAGIC))
        if start != MAGIC:
            raise RecordingFileError(f"{self.name}: not an MCAP file (starts with {start[:8]!r}, "
                                     f"not the MCAP magic {MAGIC!r})")
        self._stream.seek(0)
        try:
            header = next(iter(StreamReader(self._stream).records), None)
        except _DECODE_ERRORS as exc:
            raise RecordingFileError(f"{self.name}: corrupt MCAP header: {exc!r}") from None
        if not isinstance(header, Header):
            raise RecordingFileError(f"{self.name}: MCAP file has no header record")
        if header.profile != "ros2":
            raise RecordingFileError(f"{self.name}: MCAP profile is {header.profile!r}, not ros2")

    def _has_footer(self) -> bool:
        if self.size < 2 * len(MAGIC) + _FOOTER_SIZE:
            return False
        self._stream.seek(self.size - len(MAGIC) - _FOOTER_SIZE)
        tail = self._stream.read(_FOOTER_SIZE + len(MAGIC))
        return tail[-len(MAGIC):] == MAGIC and tail[:9] == struct.pack("<BQ", Opcode.FOOTER, 20)

    def _records(self) -> Iterator[object]:
        """The records of a file cut short, chunks broken up, up to the first incomplete or
        damaged one (a record cut by the crash, a chunk failing its CRC)."""
        self._stream.seek(0)
        records = iter(StreamReader(self._stream, validate_crcs=True).records)
        while True:
            try:
                record = next(records)
            except (StopIteration, *_DECODE_ERRORS):
                return
            yield record

    def _count(self, message: Message) -> None:
        self.counts[message.channel_id] = self.counts.get(message.channel_id, 0) + 1
        t = message.log_time
        self.start_ns = t if self.start_ns is None else min(self.start_ns, t)
        self.end_ns = t if self.end_ns is None else max(self.end_ns, t)

    def _scan(self) -> None:
        """Collect schemas, channels and counts from every complete, intact record."""
        for record in self._records():
            if isinstance(record, Schema):
                self.schemas[record.id] = record
            elif isinstance(record, Channel):
                self.channels[record.id] = record
            elif isinstance(record, Message):
                self._count(record)

    def _read_summary(self) -> None:
        self._stream.seek(0)
        reader = self._reader = SeekingReader(self._stream, validate_crcs=True)
        summary = reader.get_summary()
        if summary is None or summary.statistics is None:
            self._scan()
            self.recovered = False
            return
        self.schemas = dict(summary.schemas)
        self.channels = dict(summary.channels)
        stats = summary.statistics
        self.counts = dict(stats.channel_message_counts)
        if stats.message_count:
            self.start_ns, self.end_ns = stats.message_start_time, stats.message_end_time
        for record in reader.iter_metadata():
            if record.name == "rosbag2" and "serialized_metadata" in record.metadata:
                info = yaml.safe_load(record.metadata["serialized_metadata"]) or {}
                self.ros_distro = str(info.get("ros_distro") or "")

    def topics(self) -> list[TopicInfo]:
        """The file's channels as topics."""
        out = []
        for channel in self.channels.values():
            where = f"{self.name}: topic {channel.topic}"
            out.append(TopicInfo(
                name=channel.topic, type=self.schemas[channel.schema_id].name,
                offered_qos=tuple(parse_profiles(
                    channel.metadata.get("offered_qos_profiles"), where=where)),
                type_hash=channel.metadata.get("topic_type_hash", "")))
        return out

    def messages(self, topics: set[str] | None, start_ns: int | None) -> Iterator[RecordedMessage]:
        """Messages in log-time order (file order when recovered)."""
        wanted = {cid for cid, c in self.channels.items() if topics is None or c.topic in topics}
        try:
            if self.recovered:
                source: Iterable[object] = self._records()
            else:
                source = (m for _, _, m in self._reader.iter_messages(
                    log_time_order=True, starting_at=start_ns))
            for message in source:
                if not isinstance(message, Message) or message.channel_id not in wanted:
                    continue
                if start_ns is not None and message.log_time < start_ns:
                    continue
                channel = self.channels[message.channel_id]
                yield RecordedMessage(topic=channel.topic,
                                      type=self.schemas[channel.schema_id].name,
                                      data=message.data, log_time_ns=message.log_time,
                                      publish_time_ns=message.publish_time,
                                      sequence=message.sequence)
        except _DECODE_ERRORS as exc:
            raise RecordingFileError(f"{self.name}: corrupt MCAP data: {exc!r}") from None


def _split_index(path: Path) -> tuple[int, str]:
    match = re.search(r"_(\d+)\.mcap$", path.name)
    return (int(match.group(1)) if match else -1, path.name)


def mcap_files(directory: Path) -> list[Path]:
    """The ``.mcap`` files of a directory in split order (``bag_0``, ``bag_1``, ... ``bag_10``)."""
    return sorted(directory.glob("*.mcap"), key=_split_index)


def _bag_files(directory: Path) -> tuple[list[Path], str]:
    """The MCAP files of a bag directory, in order, and the ROS distro its metadata names."""
    meta_path = directory / METADATA_FILE
    if meta_path.is_file():
        meta = read_metadata(meta_path)
        files = [directory / name for name in meta.relative_file_paths]
        for path in files:
            if not path.is_file():
                raise RecordingFileError(f"{meta_path}: lists {path.name}, which is missing")
        return files, meta.ros_distro
    files = mcap_files(directory)
    if not files:
        raise RecordingFileError(f"{directory}: directory holds no .mcap file and no "
                                 f"{METADATA_FILE}")
    return files, ""


class RecordingReader:
    """Read a recording: a ``.mcap`` file, a bag directory, or a binary stream.

    :param source: path of a file or bag directory, or a readable, seekable stream.
    :param recover: read the completed chunks of files cut short instead of refusing them.
    """

    def __init__(self, source: str | os.PathLike[str] | BinaryIO, *,
                 recover: bool = False) -> None:
        self._owned: list[BinaryIO] = []
        self.ros_distro = ""
        self.files: list[_McapFile] = []
        try:
            if isinstance(source, (str, os.PathLike)):
                self.path: Path | None = Path(source)
                paths = self._paths()
                for path in paths:
                    stream = open(path, "rb")
                    self._owned.append(stream)
                    self.files.append(_McapFile(stream, str(path), recover=recover))
            else:
                self.path = None
                self.files.append(_McapFile(source, "<stream>", recover=recover))
            self.ros_distro = self.ros_distro or next(
                (f.ros_distro for f in self.files if f.ros_distro), "")
            self.topics = self._merge_topics()
        except BaseException:
            self.close()
            raise

    def _paths(self) -> list[Path]:
        assert self.path is not None
        if self.path.is_dir():
            paths, self.ros_distro = _bag_files(self.path)
            return paths
        if not self.path.exists():
            raise RecordingFileError(f"{self.path}: no such file or directory")
        return [self.path]

    def _merge_topics(self) -> dict[str, TopicInfo]:
        topics: dict[str, TopicInfo] = {}
        for f in self.files:
            for info in f.topics():
                known = topics.setdefault(info.name, info)
                if known.type != info.type:
                    raise RecordingFileError(f"{f.name}: topic {info.name} is {info.type} here "
                                             f"but {known.type} in an earlier file")
        return topics

    def __enter__(self) -> Self:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    def close(self) -> None:
        """Close the files this reader opened."""
        for stream in self._owned:
            stream.close()
        self._owned.clear()

    @property
    def recovered(self) -> bool:
        """Whether some file was cut short and read by recovery."""
        return any(f.recovered for f in self.files)

    @property
    def size_bytes(self) -> int:
        """Total size of the files [B]."""
        return sum(f.size for f in self.files)

    @property
    def message_counts(self) -> dict[str, int]:
        """Messages per topic."""
        counts = dict.fromkeys(self.topics, 0)
        for f in self.files:
            for cid, n in f.counts.items():
                counts[f.channels[cid].topic] += n
        return counts

    @property
    def message_count(self) -> int:
        """Messages in all files."""
        return sum(self.message_counts.values())

    @property
    def start_ns(self) -> int:
        """Log time of the first message [ns] (0 when there is none)."""
        return min((f.start_ns for f in self.files if f.start_ns is not None), default=0)

    @property
    def end_ns(self) -> int:
        """Log time of the last message [ns] (0 when there is none)."""
        return max((f.end_ns for f in self.files if f.end_ns is not None), default=0)

    @property
    def duration_ns(self) -> int:
        """Time from the first to the last message [ns]."""
        return self.end_ns - self.start_ns

    def messages(self, topics: Iterable[str] | None = None, *,
                 start_ns: int | None = None) -> Iterator[RecordedMessage]:
        """Messages of ``topics`` (default all) logged at or after ``start_ns``, in log-time order.

        Unknown topic names are refused, naming the recorded ones.
        """
        wanted = None if topics is None else set(topics)
        if wanted is not None and not wanted <= set(self.topics):
            missing = sorted(wanted - set(self.topics))
            raise RecordingError(f"topics {missing} are not in the recording; it has "
                                 f"{sorted(self.topics)}")
        for f in self.files:
            yield from f.messages(wanted, start_ns)
