"""Record to and replay from rosbag2-compatible MCAP files; pure Python, no rclpy.

``McapWriter`` writes one MCAP file (path or stream), ``BagWriter`` a bag
directory of split files plus ``metadata.yaml``; ``RecordingReader`` reads
either back, refusing bad files with a :class:`RecordingError`; ``Player``
schedules messages for republishing at their recorded relative times.
"""
from swimmer_ros.recording.bag import BagWriter
from swimmer_ros.recording.errors import (
    DefinitionNotFoundError,
    RecordingError,
    RecordingFileError,
    RecordingOptionError,
    TruncatedRecordingError,
)
from swimmer_ros.recording.metadata import TopicInfo
from swimmer_ros.recording.playback import PlaybackOptions, Player
from swimmer_ros.recording.qos import QosProfile
from swimmer_ros.recording.reader import RecordedMessage, RecordingReader
from swimmer_ros.recording.schema import MessageDefinitions
from swimmer_ros.recording.writer import McapWriter

__all__ = [
    "BagWriter", "DefinitionNotFoundError", "McapWriter", "MessageDefinitions",
    "PlaybackOptions", "Player", "QosProfile", "RecordedMessage", "RecordingError",
    "RecordingFileError", "RecordingOptionError", "RecordingReader", "TopicInfo",
    "TruncatedRecordingError",
]
