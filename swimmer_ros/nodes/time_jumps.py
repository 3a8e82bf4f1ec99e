"""A node's callback for its clock jumping backwards (sim time: /clock restarted or looped)."""
from __future__ import annotations

from collections.abc import Callable

from rclpy.clock import JumpHandle, JumpThreshold
from rclpy.duration import Duration
from rclpy.node import Node

# Any backwards step counts; forward jumps (a paused plant resuming) and the switch to sim
# time at the first /clock message are normal.
_BACKWARDS = JumpThreshold(min_forward=None, min_backward=Duration(nanoseconds=-1),
                           on_clock_change=False)


def on_time_going_back(node: Node, restart: Callable[[], None]) -> JumpHandle:
    """After each backwards jump of ``node``'s clock: log it and call ``restart()``. Keep the
    returned handle as long as the node lives."""

    def jumped(jump) -> None:
        back = -jump.delta.nanoseconds * 1e-9
        node.get_logger().warning(f"time went back {back:.3f} s (plant restarted or replay "
                                  f"looped): restarted")
        restart()

    return node.get_clock().create_jump_callback(_BACKWARDS, post_callback=jumped)
