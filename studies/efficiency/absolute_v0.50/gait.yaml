gait:
  gait: spline
  period: 1.0000033435230415
  ramp_time: 1.0
  wavelength: 1.2799897506831033
  offset: 0.0
  nodes:
  - 0.12905716331237158
  - 0.0014819080648744627
  - 0.024026245206480657
  - 0.1446283189364192
  - 0.48790259441519124
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.5000025567442866
    power_abs: 0.534764835042293
    power_net: 0.2565674439910079
    te_abs: 0.9349952053312235
    te_net: 1.9488152860181691
    strouhal: 0.3857442695021247
    t_steady: 10.000033435230415
    joint_power_peak: 0.30301873189546974
    tail_amplitude: 0.19287376587624366
    turn_rate: -3.098707891507933e-05
    converged: true
    cycles: 10
    frequency: 0.9999966564881375
provenance:
  command: 'swimmer study efficiency --work absolute --out out/studies --no-progress  # run efficiency/absolute_v0.50'
  seed: 4001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.9349952053312217
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.5
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 151.69
