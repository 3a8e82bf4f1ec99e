gait:
  gait: acceleration
  period: 1.0
  ramp_time: 0.548420480913416
  wavelength: 1.3020779687088204
  offset: 0.0
  nodes:
  - 0.46609885714573174
  - 0.307388742981049
  - 0.505027062386703
  - 0.5911054203802085
  - 0.09392831996847754
  spline_bc: not-a-knot
metrics:
  maneuver:
    accel_avg: 0.7544013999107593
    accel_peak: 3.2364670081072306
    window_speed_peak: 1.131602099866139
    window_speed_end: 1.131602099866139
    window_power_avg: 21.236447964952973
    window_power_peak: 37.66771062953771
    window_joint_power_peak: 9.999919624480386
  steady:
    speed: 1.0192731652597098
    power_abs: 23.448207144107183
    power_net: 15.11496568716139
    te_abs: 0.04346913002753242
    te_net: 0.0674346992481417
    strouhal: 0.6907763904639961
    t_steady: 4.0
    joint_power_peak: 10.545995531249373
    tail_amplitude: 0.7040898379949145
    turn_rate: 0.00029602489179209046
    converged: true
    cycles: 4
    frequency: 1.0
provenance:
  command: 'swimmer study acceleration --out out/studies --no-progress  # run acceleration/run02'
  seed: 2
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.7544013999107593
  objective: acceleration
  parameterization: acceleration
  desired_speed: null
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 32.87
