gait:
  gait: exponential
  period: 1.3449695750848212
  ramp_time: 1.0
  wavelength: 1.440015664366806
  offset: 0.0
  amplitude: 7.686066782361061e-05
  exponent: 9.697703989366765
metrics:
  steady:
    speed: 0.3000056604471834
    power_abs: 0.10281420456851938
    power_net: 0.04244938889620097
    te_abs: 2.9179398090586597
    te_net: 7.067372893889471
    strouhal: 0.3541146149421846
    t_steady: .nan
    joint_power_peak: 0.0636143764957077
    tail_amplitude: 0.1428847108773649
    turn_rate: 1.055047406366464e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 2.7307556030839416e-07
    power_abs_total: 0.08056146749853599
    frequency: 0.7435112425773159
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/cmaes_v0.30_r03'
  seed: 4003
  algorithm: cmaes
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.9179398090586597
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 15.81
