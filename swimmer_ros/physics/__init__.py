"""Physics core: the planar n-link swimmer of thesis Chapter 2 (no rclpy)."""
