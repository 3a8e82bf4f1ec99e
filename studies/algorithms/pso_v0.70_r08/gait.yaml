gait:
  gait: exponential
  period: 1.0000197054079805
  ramp_time: 1.0
  wavelength: 1.485560242027774
  offset: 0.0
  amplitude: 0.04157691101020935
  exponent: 2.6725907855817566
metrics:
  steady:
    speed: 0.7000481241464711
    power_abs: 2.5892491744953476
    power_net: 1.403055284871779
    te_abs: 0.270367228863909
    te_net: 0.49894550250059916
    strouhal: 0.4804564327465971
    t_steady: .nan
    joint_power_peak: 1.0114702482089233
    tail_amplitude: 0.336349252246997
    turn_rate: 2.566121952792151e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 4.3953761701308146e-08
    power_abs_total: 1.4320426003210438
    frequency: 0.999980294980315
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.70_r08'
  seed: 1008
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.270367228863909
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 14.55
