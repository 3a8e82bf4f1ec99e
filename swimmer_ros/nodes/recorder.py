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

import os
import sys
import time
from collections.abc import Sequence
from typing import Any

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.expand_topic_name import expand_topic_name
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions
from rclpy.subscription import MessageInfo, Subscription
from rclpy.topic_or_service_is_hidden import topic_or_service_is_hidden

from swimmer_ros.nodes.bag_nodes import message_class, node_main, stop_on_signals
from swimmer_ros.nodes.bag_options import RECORD_HELP, RecordOptions, add_record_arguments
from swimmer_ros.nodes.qos import from_rclpy_qos, to_rclpy_qos
from swimmer_ros.recording.bag import BagWriter
from swimmer_ros.recording.errors import RecordingError
from swimmer_ros.recording.qos import QosProfile, request_profile

# At most this many queued messages are taken per callback, so timers still run under load.
_DRAIN_LIMIT = 1000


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
    :param options: which topics, queue depth, polling and flush intervals (the writer's
        options in it are :func:`run_recorder`'s, which made ``writer``).
    """

    def __init__(self, writer: BagWriter, options: RecordOptions, *,
                 node_name: str = "swimmer_recorder", **node_kwargs: Any) -> None:
        super().__init__(node_name, **node_kwargs)
        self.writer = writer
        self._wanted = {expand_topic_name(t, self.get_name(), self.get_namespace())
                        for t in options.topics}
        self._all = options.all_topics
        self._include_hidden = options.include_hidden
        self._depth = options.queue_depth
        self._sinks: dict[str, _TopicSink] = {}
        self.unrecorded: dict[str, str] = {}
        self.create_timer(options.polling_interval_s, self._discover)
        self.create_timer(options.flush_interval_s, self.writer.flush)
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


def run_recorder(options: RecordOptions, ros_args: Sequence[str] | None = None) -> int:
    """Record as ``options`` say until SIGINT/SIGTERM, then print what was recorded."""
    max_duration = (None if options.max_bag_duration_s is None
                    else int(options.max_bag_duration_s * 1e9))
    stop, restore = stop_on_signals()
    rclpy.init(args=ros_args, signal_handler_options=SignalHandlerOptions.NO)
    try:
        with BagWriter(options.output or _default_output(), max_file_size=options.max_bag_size,
                       max_file_duration_ns=max_duration, compression=options.compression,
                       chunk_size=options.chunk_size,
                       ros_distro=os.environ.get("ROS_DISTRO", "")) as writer:
            node = RecorderNode(writer, options)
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


def main(args: list[str] | None = None) -> int:
    """Console entry point (``ros2 run swimmer_ros recorder [options] [--ros-args ...]``)."""
    return node_main("recorder", RECORD_HELP, add_record_arguments,
                     lambda ns, ros_args: run_recorder(RecordOptions.from_args(ns), ros_args),
                     args)


if __name__ == "__main__":
    sys.exit(main())
