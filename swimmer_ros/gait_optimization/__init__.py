"""The thesis's gait optimizations wired together (pure Python, no rclpy).

- ``parameterizations``: search spaces (parameter vector <-> gait, thesis bounds);
- ``objectives``: efficiency (eqs. 3.1-3.2) and acceleration (eqs. 5.3-5.4), vectorized;
- ``runs``: one optimization on disk (spec, checkpoints, resume, outputs);
- ``studies``: the four studies as resumable plans of runs;
- ``tables``: the controllers' gait table from study outputs;
- ``summary``, ``report``, ``plots``: the reproduction report beside the thesis's figures.
"""
