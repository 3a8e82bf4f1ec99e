"""Closed-loop scenarios of thesis Ch. 5.4 (speed steps, waypoint mission) and their metrics."""
