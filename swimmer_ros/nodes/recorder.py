"""Recorder node: raw CDR subscriptions written to a bag by :class:`BagWriter`.

The node only finds topics, subscribes with ``raw=True`` and hands each message
with its receive time (log time) and the rmw send time (publish time, as
rosbag2 stores it: ``ros2 bag play --message-order sent`` and PlotJuggler use it)
to the writer. Topics are looked for every polling interval, so topics that
appear later are recorded too; a topic whose type has no definition or cannot
be imported is logged once and listed in :attr:`RecorderNode.unrecorded`.
SIGINT and SIGTERM stop :func:`run_recorder`, which then finalizes the bag.
"""
from __future__ import annotations

import argparse
import importlib
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Sequence
from typing import Any

import rclpy
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.expand_topic_name import expand_topic_name
from rclpy.node import Node
from rclpy.qos import (
    DurabilityPolicy,
    HistoryPolicy,
    LivelinessPolicy,
    QoSProfile,
    ReliabilityPolicy,
)
from rclpy.signals import SignalHandlerOptions
from rclpy.subscription import MessageInfo, Subscription
from rclpy.topic_or_service_is_hidden import topic_or_service_is_hidden

from swimmer_ros.cli import record_cmd
from swimmer_ros.recording.bag import BagWriter
from swimmer_ros.recording.errors import RecordingError, RecordingOptionError
from swimmer_ros.recording.qos import QosProfile, request_profile

# At most this many queued messages are taken per callback, so timers still run under load.
_DRAIN_LIMIT = 1000
_POLICIES = (("history", HistoryPolicy), ("reliability", ReliabilityPolicy),
             ("durability", DurabilityPolicy), ("liveliness", LivelinessPolicy))


def message_class(type_name: str) -> type:
    """The Python class of ``pkg/msg/Type``; raises ``ImportError`` when it is not installed."""
    package, _, name = type_name.rpartition("/")
    package = package.split("/", 1)[0]
    try:
        return getattr(importlib.import_module(f"{package}.msg"), name)
    except AttributeError:
        raise ImportError(f"{package}.msg has no message {name}") from None


def from_rclpy_qos(profile: QoSProfile) -> QosProfile:
    """The core's copy of an rclpy QoS profile."""
    return QosProfile(
        **{field: enum(getattr(profile, field)).name.lower() for field, enum in _POLICIES},
        depth=profile.depth,
        deadline_ns=profile.deadline.nanoseconds, lifespan_ns=profile.lifespan.nanoseconds,
        liveliness_lease_duration_ns=profile.liveliness_lease_duration.nanoseconds,
        avoid_ros_namespace_conventions=profile.avoid_ros_namespace_conventions)


def to_rclpy_qos(profile: QosProfile) -> QoSProfile:
    """An rclpy QoS profile from the core's; unknown policies become the system default."""
    def policy(field: str, enum: Any) -> Any:
        member = enum.__members__.get(getattr(profile, field).upper())
        return enum.SYSTEM_DEFAULT if member in (None, enum.UNKNOWN) else member

    return QoSProfile(
        **{field: policy(field, enum) for field, enum in _POLICIES}, depth=profile.depth,
        deadline=Duration(nanoseconds=profile.deadline_ns),
        lifespan=Duration(nanoseconds=profile.lifespan_ns),
        liveliness_lease_duration=Duration(nanoseconds=profile.liveliness_lease_duration_ns),
        avoid_ros_namespace_conventions=profile.avoid_ros_namespace_conventions)


def check_options(topics: Sequence[str], all_topics: bool, queue_depth: int,
                  polling_interval_s: float, flush_interval_s: float) -> None:
    """Refuse named topics together with all topics (or neither) and out-of-range settings."""
    if bool(topics) == all_topics:
        raise RecordingOptionError("give either topics to record or --all, not both/neither")
    if queue_depth < 1:
        raise RecordingOptionError(f"queue_depth={queue_depth} must be at least 1")
    for name, value in (("polling_interval", polling_interval_s),
                        ("flush_interval", flush_interval_s)):
        if not value > 0:
            raise RecordingOptionError(f"{name}={value} s must be positive")


def split_ros_args(argv: Sequence[str]) -> tuple[list[str], list[str]]:
    """``(options, ros_args)``: what precedes ``--ros-args`` (program name dropped), and the
    program name plus ``--ros-args ...`` for ``rclpy.init``. Unlike ``remove_ros_args`` this
    keeps options such as ``--remap /a:=/b`` that look like legacy remapping rules.
    """
    argv = list(argv)
    cut = argv.index("--ros-args") if "--ros-args" in argv else len(argv)
    return argv[1:cut], argv[:1] + argv[cut:]


def stop_on_signals() -> tuple[threading.Event, Callable[[], None]]:
    """An event that SIGINT and SIGTERM set, and a function restoring the previous handlers."""
    stop = threading.Event()
    previous = {sig: signal.signal(sig, lambda *_: stop.set())
                for sig in (signal.SIGINT, signal.SIGTERM)}

    def restore() -> None:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return stop, restore


class _TopicSink:
    """Subscription callback of one topic: writes the message and drains the queue."""

    def __init__(self, node: RecorderNode, topic: str, msg_type: type) -> None:
        self.node = node
        self.topic = topic
        self.msg_type = msg_type
        self.subscription: Subscription | None = None
        self.request: QosProfile | None = None

    def __call__(self, data: bytes, info: MessageInfo) -> None:
        self.node.write(self.topic, data, info)
        sub = self.subscription
        if sub is None:
            return
        # Take what else is queued now: one executor wake-up per message cannot keep up
        # with thousands of messages per second.
        with sub.handle:
            for _ in range(_DRAIN_LIMIT):
                taken = sub.handle.take_message(sub.msg_type, True)
                if taken is None:
                    break
                self.node.write(self.topic, taken[0], taken[1])


class RecorderNode(Node):
    """Subscribes to the chosen topics (or all) as raw CDR and writes them to ``writer``.

    :param writer: the bag; the caller closes it after destroying the node.
    :param topics: topic names to record (relative names are expanded).
    :param all_topics: record every topic, including those appearing later.
    :param include_hidden: with ``all_topics``, also hidden topics.
    :param queue_depth: subscription queue per topic [messages].
    :param polling_interval_s: how often to look for topics [s].
    :param flush_interval_s: how often to close the open chunk [s].
    """

    def __init__(self, writer: BagWriter, topics: Sequence[str] = (), *,
                 all_topics: bool = False, include_hidden: bool = False,
                 queue_depth: int = 1000, polling_interval_s: float = 0.1,
                 flush_interval_s: float = 1.0, node_name: str = "swimmer_recorder",
                 **node_kwargs: Any) -> None:
        super().__init__(node_name, **node_kwargs)
        check_options(topics, all_topics, queue_depth, polling_interval_s, flush_interval_s)
        self.writer = writer
        self._wanted = {expand_topic_name(t, self.get_name(), self.get_namespace())
                        for t in topics}
        self._all = all_topics
        self._include_hidden = include_hidden
        self._depth = queue_depth
        self._sinks: dict[str, _TopicSink] = {}
        self.unrecorded: dict[str, str] = {}
        self.create_timer(polling_interval_s, self._discover)
        self.create_timer(flush_interval_s, self.writer.flush)
        self._discover()

    @property
    def recorded_topics(self) -> list[str]:
        """Topics subscribed to so far."""
        return sorted(self._sinks)

    @property
    def missing_topics(self) -> list[str]:
        """Requested topics that have not (yet) appeared with a publisher."""
        return sorted(self._wanted - set(self._sinks) - set(self.unrecorded))

    def _selected(self, topic: str) -> bool:
        if self._all:
            return self._include_hidden or not topic_or_service_is_hidden(topic)
        return topic in self._wanted

    def _refuse(self, topic: str, reason: str) -> None:
        self.unrecorded[topic] = reason
        self.get_logger().error(f"not recording {topic}: {reason}")

    def _discover(self) -> None:
        for topic, types in self.get_topic_names_and_types():
            if topic in self._sinks:
                self._adapt(topic)
                continue
            if topic in self.unrecorded or not self._selected(topic):
                continue
            publishers = self.get_publishers_info_by_topic(topic)
            if not publishers:
                continue  # its QoS is learnt from its publishers
            if len(types) != 1:
                self._refuse(topic, f"it is published with several types {types}")
                continue
            try:
                cls = message_class(types[0])
                self.writer.add_topic(topic, types[0], offered_qos=[
                    from_rclpy_qos(p.qos_profile) for p in publishers])
            except (ImportError, RecordingError) as exc:
                self._refuse(topic, str(exc))
                continue
            sink = _TopicSink(self, topic, cls)
            sink.request = request_profile(self.writer.topics[topic].offered_qos, self._depth)
            sink.subscription = self.create_subscription(cls, topic, sink,
                                                         to_rclpy_qos(sink.request), raw=True)
            self._sinks[topic] = sink
            self.get_logger().info(f"recording {topic} ({types[0]})")

    def _adapt(self, topic: str) -> None:
        """Subscribe again, with weaker QoS, when a publisher appears that the subscription
        cannot match (a volatile one beside latched ones, a best-effort one beside reliable
        ones): rosbag2 only warns and loses that publisher's messages."""
        sink = self._sinks[topic]
        offers = [from_rclpy_qos(p.qos_profile) for p in self.get_publishers_info_by_topic(topic)]
        request = request_profile(offers, self._depth) if offers else sink.request
        weaker = ((sink.request.reliability == "reliable" and request.reliability != "reliable")
                  or (sink.request.durability == "transient_local"
                      and request.durability != "transient_local"))
        if not weaker:
            return
        self.destroy_subscription(sink.subscription)
        sink.request = request
        sink.subscription = self.create_subscription(sink.msg_type, topic, sink,
                                                     to_rclpy_qos(request), raw=True)
        self.get_logger().info(f"{topic}: a publisher offers {request.reliability}/"
                               f"{request.durability}; subscribed again to match it")

    def write(self, topic: str, data: bytes, info: MessageInfo) -> None:
        """Write one received message: log time = receive time (on the node's clock, so sim
        time under ``use_sim_time``), publish time = the rmw send time [ns since epoch]."""
        received = info.get("received_timestamp") or time.time_ns()
        clock = self.get_clock()
        log_time = clock.now().nanoseconds if clock.ros_time_is_active else received
        # rmw gives 0 where the middleware does not tell the send time (rosbag2 then stores
        # 0); the system receive time is the closest value on the same clock.
        publish_time = info.get("source_timestamp") or received
        self.writer.write(topic, data, log_time, publish_time,
                          info.get("publication_sequence_number") or 0)


def _default_output() -> str:
    return time.strftime("rosbag2_%Y_%m_%d-%H_%M_%S")


def run_recorder(args: argparse.Namespace, ros_args: list[str] | None = None) -> int:
    """Record as ``args`` say (see :mod:`swimmer_ros.cli.record_cmd`) until SIGINT/SIGTERM."""
    check_options(args.topics, args.all, args.queue_depth, args.polling_interval / 1000.0,
                  args.flush_interval)
    max_duration = None if args.max_bag_duration is None else int(args.max_bag_duration * 1e9)
    stop, restore = stop_on_signals()
    rclpy.init(args=ros_args, signal_handler_options=SignalHandlerOptions.NO)
    try:
        with BagWriter(args.output or _default_output(), max_file_size=args.max_bag_size,
                       max_file_duration_ns=max_duration, compression=args.compression,
                       chunk_size=args.chunk_size,
                       ros_distro=os.environ.get("ROS_DISTRO", "")) as writer:
            node = RecorderNode(writer, args.topics, all_topics=args.all,
                                include_hidden=args.include_hidden_topics,
                                queue_depth=args.queue_depth,
                                polling_interval_s=args.polling_interval / 1000.0,
                                flush_interval_s=args.flush_interval)
            print(f"recording to {writer.directory}", file=sys.stderr, flush=True)
            executor = SingleThreadedExecutor()
            executor.add_node(node)
            try:
                while not stop.is_set():
                    executor.spin_once(timeout_sec=0.1)
                for _ in range(5):  # take what arrived before the signal
                    executor.spin_once(timeout_sec=0.02)
            finally:
                executor.shutdown()
                missing, unrecorded = node.missing_topics, dict(node.unrecorded)
                node.destroy_node()
    finally:
        restore()
        rclpy.try_shutdown()
    for topic in missing:
        print(f"not recorded: {topic}: never published", file=sys.stderr)
    for topic, reason in unrecorded.items():
        print(f"not recorded: {topic}: {reason}", file=sys.stderr)
    counts = ", ".join(f"{t}: {n}" for t, n in sorted(writer.message_counts.items()))
    print(f"recorded {writer.message_count} messages to {writer.directory} ({counts})",
          file=sys.stderr)
    return 0


def node_main(prog: str, command: Any, runner: Any, args: list[str] | None) -> int:
    """A bag node's console entry point: the CLI command's options before ``--ros-args``,
    ROS arguments after; a bad bag or option is one line on stderr and status 2."""
    own, ros_args = split_ros_args(sys.argv if args is None else args)
    parser = argparse.ArgumentParser(prog=prog, description=command.HELP)
    command.add_arguments(parser)
    options = parser.parse_args(own)
    try:
        return runner(options, ros_args=ros_args)
    except (KeyboardInterrupt, ExternalShutdownException):
        return 130
    except RecordingError as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return 2


def main(args: list[str] | None = None) -> int:
    """Console entry point (``ros2 run swimmer_ros recorder [options] [--ros-args ...]``)."""
    return node_main("recorder", record_cmd, run_recorder, args)


if __name__ == "__main__":
    sys.exit(main())
