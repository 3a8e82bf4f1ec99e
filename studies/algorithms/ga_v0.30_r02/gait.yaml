gait:
  gait: exponential
  period: 2.2698412698412698
  ramp_time: 1.0
  wavelength: 1.6666666666666665
  offset: 0.0
  amplitude: 0.047619047619047616
  exponent: 2.283464566929134
metrics:
  steady:
    speed: 0.3000740687989986
    power_abs: 0.2102613221939687
    power_net: 0.10937747680923662
    te_abs: 1.4271482061840006
    te_net: 2.743472217066706
    strouhal: 0.4510526542333556
    t_steady: .nan
    joint_power_peak: 0.08097025213656431
    tail_amplitude: 0.30722121179952216
    turn_rate: 3.837777749736591e-08
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 4.018015742347758e-07
    power_abs_total: 0.12393709280570299
    frequency: 0.4405594405594406
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/ga_v0.30_r02'
  seed: 2002
  algorithm: ga
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 1.4271482061840006
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 27.42
