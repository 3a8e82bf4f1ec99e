gait:
  gait: exponential
  period: 1.0000000000000417
  ramp_time: 1.0
  wavelength: 1.4933333333198304
  offset: 0.0
  amplitude: 0.040739128632120425
  exponent: 2.7023397919426144
metrics:
  steady:
    speed: 0.6999999999133754
    power_abs: 2.5871440691054093
    power_net: 1.4241444963263388
    te_abs: 0.27056861976589636
    te_net: 0.49152315774071026
    strouhal: 0.4824250511066124
    t_steady: .nan
    joint_power_peak: 1.0048431593837643
    tail_amplitude: 0.3376975357328529
    turn_rate: 1.8438606084677297e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.972705947422294e-08
    power_abs_total: 1.4516553583131784
    frequency: 0.9999999999999583
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.70_r01'
  seed: 5001
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.27056861969085816
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 10.72
