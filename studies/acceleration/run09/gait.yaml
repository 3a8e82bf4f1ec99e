gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.5134160512716036
  wavelength: 1.309144234323542
  offset: 0.0
  nodes:
  - 0.4446703392915461
  - 0.3107670781976259
  - 0.4933964461210261
  - 0.5957309306188784
  - 0.08782952166865333
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.754867854652515
    accel_peak: 3.3404148642094933
    window_speed_peak: 1.1323017819787726
    window_speed_end: 1.1323017819787726
    window_power_avg: 21.469838883080598
    window_power_peak: 36.98743852535042
    window_joint_power_peak: 9.999946007274364
  steady:
    speed: 1.0166288794547425
    power_abs: 23.2383179288482
    power_net: 15.152729012973232
    te_abs: 0.04374795467415017
    te_net: 0.06709213096758615
    strouhal: 0.6935453968443639
    t_steady: 4.0
    joint_power_peak: 10.513254734581292
    tail_amplitude: 0.7050782796448803
    turn_rate: 0.00027813755373773397
    converged: true
    cycles: 4
    frequency: 1.0
provenance:
  command: 'swimmer study acceleration --out out/studies --no-progress  # run acceleration/run09'
  seed: 9
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.754867854652515
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 61.44
