"""The plant's logic besides the physics, without ROS: pacing and lockstep
(:mod:`~swimmer_ros.sim.pacing`), trajectory refusal, counting and reset
(:mod:`~swimmer_ros.sim.plant`). The plant node only converts messages and calls these."""
