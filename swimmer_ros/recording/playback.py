"""Timing of a replay: when each recorded message is due, and the bag time in between.

A message logged at ``t`` is due ``(t - t0) / rate`` after the play started,
where ``t0`` is the first log time plus the start offset. The player only calls
the functions it is given (publishers, a clock, a wait), so it runs without ROS
and with a fake clock; the replayer node hands it publishers.

One clock on ``/clock``: a recording that holds ``/clock`` (a sim-time graph
records the plant's clock) replays it as recorded, in its place among the
other messages; only a recording without one gets a generated bag clock,
``t0 + rate * elapsed`` at ``clock_hz``. Publishing both would interleave two
clocks, the sim time and the log time, and make time jump back and forth.
"""
from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Literal

from swimmer_ros.errors import check_range
from swimmer_ros.recording.errors import RecordingOptionError
from swimmer_ros.recording.reader import RecordedMessage, RecordingReader

CLOCK_TOPIC = "/clock"


@dataclass(frozen=True)
class PlaybackOptions:
    """How to replay.

    :param rate: speed factor (2.0 plays twice as fast), in (0, 1000].
    :param start_offset_s: skip this much of the recording's start [s], >= 0.
    :param loop: start over at the end until stopped.
    :param clock_hz: publish a clock: the recorded ``/clock`` when there is one, else the
        bag time at this rate [Hz]; 0 publishes none.
    :param delay_s: wait this long before the first message [s], e.g. for subscribers to match.
    """

    rate: float = 1.0
    start_offset_s: float = 0.0
    loop: bool = False
    clock_hz: float = 0.0
    delay_s: float = 0.0

    def __post_init__(self) -> None:
        check_range("PlaybackOptions", "rate", self.rate, 0.0, 1000.0, low_open=True,
                    error=RecordingOptionError)
        check_range("PlaybackOptions", "start_offset_s", self.start_offset_s, 0.0, 1e9, "s",
                    error=RecordingOptionError)
        check_range("PlaybackOptions", "clock_hz", self.clock_hz, 0.0, 1000.0, "Hz",
                    error=RecordingOptionError)
        check_range("PlaybackOptions", "delay_s", self.delay_s, 0.0, 3600.0, "s",
                    error=RecordingOptionError)


def _wait_on_event(stop: threading.Event, timeout_s: float) -> bool:
    return stop.wait(timeout_s)


class Player:
    """Calls ``publish`` for each message when it is due, and ``publish_clock`` with bag time.

    :param reader: the recording (messages are read lazily, in log-time order).
    :param options: timing options.
    :param publish: called with each due message.
    :param publish_clock: called with the bag time [ns] at ``options.clock_hz`` when the
        clock is generated (see :attr:`clock_source`).
    :param topics: topics to replay (default all); with ``clock_hz`` a recorded ``/clock``
        is replayed too.
    :param now_ns: monotonic clock [ns].
    :param wait: ``wait(stop, timeout_s)`` sleeps up to ``timeout_s`` [s] and returns whether
        ``stop`` is set; default ``stop.wait``.
    """

    def __init__(self, reader: RecordingReader, options: PlaybackOptions,
                 publish: Callable[[RecordedMessage], None], *,
                 publish_clock: Callable[[int], None] | None = None,
                 topics: Iterable[str] | None = None,
                 now_ns: Callable[[], int] = time.monotonic_ns,
                 wait: Callable[[threading.Event, float], bool] = _wait_on_event) -> None:
        self._reader = reader
        self._options = options
        self._publish = publish
        selected = set(reader.topics) if topics is None else set(topics)
        if options.clock_hz > 0 and CLOCK_TOPIC in reader.topics:
            selected.add(CLOCK_TOPIC)
        self.topics = sorted(selected)
        self.clock_source: Literal["recorded", "generated"] | None = (
            "recorded" if CLOCK_TOPIC in selected
            else "generated" if options.clock_hz > 0 else None)
        self._publish_clock = publish_clock if self.clock_source == "generated" else None
        self._now = now_ns
        self._wait = wait
        self._clock_period_ns = int(1e9 / options.clock_hz) if options.clock_hz > 0 else 0
        self.bag_start_ns = reader.start_ns + int(options.start_offset_s * 1e9)
        self.published = 0

    def run(self, stop: threading.Event | None = None) -> int:
        """Play (every loop) until the end or ``stop`` is set; returns messages published."""
        stop = stop or threading.Event()
        if self._options.delay_s and self._wait(stop, self._options.delay_s):
            return self.published
        while not stop.is_set():
            self._play_once(stop)
            if not self._options.loop:
                break
        return self.published

    def _play_once(self, stop: threading.Event) -> None:
        rate = self._options.rate
        wall0 = self._now()
        next_clock = wall0
        messages = self._reader.messages(self.topics, start_ns=self.bag_start_ns)
        for message in messages:
            due = wall0 + int((message.log_time_ns - self.bag_start_ns) / rate)
            while True:
                now = self._now()
                if self._publish_clock is not None and now >= next_clock:
                    self._publish_clock(self.bag_start_ns + int((now - wall0) * rate))
                    period = self._clock_period_ns
                    next_clock += period * (1 + (now - next_clock) // period)
                wake = due if self._publish_clock is None else min(due, next_clock)
                if now >= due:
                    break
                if self._wait(stop, max(0, wake - now) / 1e9):
                    return
            if stop.is_set():
                return
            self._publish(message)
            self.published += 1
