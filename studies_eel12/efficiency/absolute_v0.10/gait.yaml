gait:
  gait: spline
  period: 2.6960911066132125
  ramp_time: 1.0
  wavelength: 1.094791204858257
  offset: 0.0
  nodes:
  - 0.06772582346608372
  - 0.0007870237237427607
  - 0.014502404211558965
  - 0.018943345083353505
  - 0.4812079404073879
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.10002373263170905
    power_abs: 0.002142273352505072
    power_net: 0.000955605621414082
    te_abs: 46.69046203405652
    te_net: 104.67051510611287
    strouhal: 0.3768046248711691
    t_steady: .nan
    joint_power_peak: 0.001582752237456929
    tail_amplitude: 0.10161406977560247
    turn_rate: 2.987906810471459e-12
    converged: true
    cycles: 9.25
    status: limit_cycle
    residual: 1.558641000383828e-11
    frequency: 0.37090734713938667
problem: null
provenance:
  command: 'swimmer study efficiency --work absolute --budget efficiency=100x300 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run efficiency/absolute_v0.10'
  seed: 1
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 46.690462034056495
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.1
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 132.04
