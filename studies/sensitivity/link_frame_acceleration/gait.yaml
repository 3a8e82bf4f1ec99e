gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.5399273998737731
  wavelength: 1.3383931272508103
  offset: 0.0
  nodes:
  - 0.059214021155798095
  - 0.29771868127255074
  - 0.3666657793896632
  - 0.7455772783422785
  - 0.21269901567606853
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.8335153315806076
    accel_peak: 3.571722782703131
    window_speed_peak: 1.2502729973709115
    window_speed_end: 1.2502729973709115
    window_power_avg: 18.309973425566334
    window_power_peak: 31.94551892042543
    window_joint_power_peak: 9.999155822613396
  steady:
    speed: 1.032898690266895
    power_abs: 19.492694273845046
    power_net: 15.94003477667356
    te_abs: 0.05298901607731161
    te_net: 0.06479902363691362
    strouhal: 0.6592442602067049
    t_steady: .nan
    joint_power_peak: 9.8252653677277
    tail_amplitude: 0.6809325329334737
    turn_rate: 8.701351444928562e-11
    converged: true
    cycles: 4.5
    status: limit_cycle
    residual: 1.9500924060470582e-10
    power_abs_total: 15.94003477667356
    frequency: 1.0
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/link_frame_acceleration'
  seed: 5001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.8335153315806076
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 26.93
