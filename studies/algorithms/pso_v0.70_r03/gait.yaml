gait:
  gait: exponential
  period: 1.0000184707821465
  ramp_time: 1.0
  wavelength: 1.4916434445144284
  offset: 0.0
  amplitude: 0.041080461599065615
  exponent: 2.689209191726291
metrics:
  steady:
    speed: 0.700018988923441
    power_abs: 2.5878771668671763
    power_net: 1.4165960065091805
    te_abs: 0.2704993103559346
    te_net: 0.49415569838323165
    strouhal: 0.48157275320827103
    t_steady: .nan
    joint_power_peak: 1.006955180665497
    tail_amplitude: 0.3371162984806272
    turn_rate: 2.4824389103062837e-09
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 4.184600085223247e-08
    power_abs_total: 1.444995005968802
    frequency: 0.9999815295590171
problem: null
provenance:
  command: 'swimmer study algorithms --out /work/rerun/studies --no-progress  # run algorithms/pso_v0.70_r03'
  seed: 1003
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.2704993103559346
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 25.44
