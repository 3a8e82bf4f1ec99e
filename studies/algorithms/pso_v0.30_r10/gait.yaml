gait:
  gait: exponential
  period: 1.3059779969379743
  ramp_time: 1.0
  wavelength: 1.5872784754610423
  offset: 0.0
  amplitude: 6.182836689407539e-05
  exponent: 9.894160135851227
metrics:
  steady:
    speed: 0.3003278366570796
    power_abs: 0.10266332492842334
    power_net: 0.042285119906148576
    te_abs: 2.9253663551854334
    te_net: 7.102447322454197
    strouhal: 0.3502881035449131
    t_steady: .nan
    joint_power_peak: 0.06360927064873945
    tail_amplitude: 0.13739054170769488
    turn_rate: 2.2062867214062318e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 5.623195920578448e-07
    power_abs_total: 0.08398304667537793
    frequency: 0.765709684500522
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.30_r10'
  seed: 10
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.9253663551854334
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 17.75
