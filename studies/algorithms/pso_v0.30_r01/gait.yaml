gait:
  gait: exponential
  period: 1.3435690784807945
  ramp_time: 1.0
  wavelength: 1.2709912568417125
  offset: 0.0
  amplitude: 6.846614532662413e-05
  exponent: 9.863973080609794
metrics:
  steady:
    speed: 0.30051629867517
    power_abs: 0.103141058694054
    power_net: 0.04030048244077464
    te_abs: 2.9136437271464084
    te_net: 7.456890847815707
    strouhal: 0.3526141735437717
    t_steady: .nan
    joint_power_peak: 0.06416924186785533
    tail_amplitude: 0.14237305249714538
    turn_rate: 5.223622631839805e-08
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 1.3875563471592863e-07
    power_abs_total: 0.0765699839145805
    frequency: 0.7442862566699762
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.30_r01'
  seed: 1
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.9136437271464084
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 24.16
