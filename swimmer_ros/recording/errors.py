"""Errors of the recording core; each names the file, topic or option it refuses."""
from swimmer_ros.errors import ParameterError, SwimmerError


class RecordingError(SwimmerError):
    """Base of every error raised while writing, reading or replaying a recording."""


class RecordingOptionError(ParameterError, RecordingError):
    """A writer or playback option is out of range or unknown."""


class DefinitionNotFoundError(RecordingError, LookupError):
    """No ``.msg`` definition was found for a message type."""


class RecordingFileError(RecordingError, OSError):
    """A file or bag directory is missing, empty, not MCAP or corrupt."""


class TruncatedRecordingError(RecordingFileError):
    """An MCAP file ends without its footer (its writer was killed); ``recover=True`` reads it."""
