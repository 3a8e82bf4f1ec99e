gait:
  gait: exponential
  period: 2.2063492063492065
  ramp_time: 1.0
  wavelength: 1.6666666666666665
  offset: 0.0
  amplitude: 0.047619047619047616
  exponent: 2.204724409448819
metrics:
  steady:
    speed: 0.3002025917973636
    power_abs: 0.21233944847481356
    power_net: 0.10202702978195581
    te_abs: 1.413786246284669
    te_net: 2.942382939490967
    strouhal: 0.43582866736946463
    t_steady: .nan
    joint_power_peak: 0.08180179562093981
    tail_amplitude: 0.2886718806003604
    turn_rate: 7.004047528414317e-08
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 9.330035245392599e-07
    power_abs_total: 0.12303367237484525
    frequency: 0.4532374100719424
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.30_r08'
  seed: 2008
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.413786246284669
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 11.64
