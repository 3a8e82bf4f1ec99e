gait:
  gait: exponential
  period: 1.3363982915981074
  ramp_time: 1.0
  wavelength: 1.4025733823980753
  offset: 0.0
  amplitude: 7.22556635205937e-05
  exponent: 9.764212780495628
metrics:
  steady:
    speed: 0.300031530244856
    power_abs: 0.10266056091531923
    power_net: 0.04131260820156503
    te_abs: 2.9225588441148354
    te_net: 7.262468851663789
    strouhal: 0.3521762438440564
    t_steady: .nan
    joint_power_peak: 0.0635527129631967
    tail_amplitude: 0.14120915882257784
    turn_rate: 1.609929721032061e-07
    converged: true
    cycles: 5.6875
    status: limit_cycle
    residual: 4.1297142330936947e-07
    power_abs_total: 0.0796689622530067
    frequency: 0.7482799149676915
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.30_r07'
  seed: 7
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 2.9225588441148354
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.3
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 21.03
