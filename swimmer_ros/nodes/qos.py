"""QoS profiles of the graph (REP 2003) and the event settings of high-rate endpoints.

* ``SENSOR`` (best effort, depth 5): odom, joint_states, power.
* ``COMMAND`` (reliable, depth 10): trajectories, gait commands, goals, progress.
* ``LATCHED`` (reliable, transient local, depth 1): one-shot goal publishers (``swimmer goal``);
  they match both volatile and transient-local subscribers.

rclpy attaches default QoS-event handlers (incompatible QoS / type warnings) to every
publisher and subscription, and its executor visits each of them in every wait: with
about 60 of them in the graph that is most of the per-message cost. ``QUIET_PUB`` and
``QUIET_SUB`` leave them out on the fixed, internal high-rate links; the user-facing goal
topics (``speed_goal``, ``mission`` subscriptions) keep the warnings.
"""
from __future__ import annotations

from rclpy.event_handler import PublisherEventCallbacks, SubscriptionEventCallbacks
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data

SENSOR = qos_profile_sensor_data
COMMAND = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)


def quiet_pub() -> dict:
    """Keyword arguments for ``create_publisher`` without default event handlers."""
    return {"event_callbacks": PublisherEventCallbacks(use_default_callbacks=False)}


def quiet_sub() -> dict:
    """Keyword arguments for ``create_subscription`` without default event handlers."""
    return {"event_callbacks": SubscriptionEventCallbacks(use_default_callbacks=False)}
