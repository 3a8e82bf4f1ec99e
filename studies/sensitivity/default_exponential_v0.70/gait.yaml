gait:
  gait: exponential
  period: 1.0008549586966369
  ramp_time: 1.0
  wavelength: 1.5104879966011286
  offset: 0.0
  amplitude: 0.04153031516325852
  exponent: 2.6636482095951575
metrics:
  steady:
    speed: 0.700000225782761
    power_abs: 2.596160551678338
    power_net: 1.4326491294138317
    te_abs: 0.26962902018144924
    te_net: 0.4886054871433636
    strouhal: 0.48063832400866574
    t_steady: .nan
    joint_power_peak: 1.006853893849886
    tail_amplitude: 0.3367345835592276
    turn_rate: -1.3100231921728837e-10
    converged: true
    cycles: 5.75
    status: limit_cycle
    residual: 1.1084677278683618e-09
    power_abs_total: 1.4675386767070933
    frequency: 0.9991457716333341
problem: null
provenance:
  command: 'swimmer study sensitivity --out studies --no-progress  # run sensitivity/default_exponential_v0.70'
  seed: 1001
  algorithm: pso
  budget:
    population: 60
    iterations: 150
    evaluations: 9000
  fitness: 0.26962902018144924
  objective: efficiency
  parameterization: exponential
  desired_speed: 0.7
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 43.55
