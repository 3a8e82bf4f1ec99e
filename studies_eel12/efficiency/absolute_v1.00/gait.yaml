gait:
  gait: spline
  period: 1.0052873545902128
  ramp_time: 1.0
  wavelength: 2.9876334754502145
  offset: 0.0
  nodes:
  - 0.9126542338117127
  - 0.7957243744837007
  - 0.7017181842728909
  - 0.6409635643996939
  - 0.4100409937046936
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 1.000004018781656
    power_abs: 50.993683880423525
    power_net: 41.91476463015521
    te_abs: 0.019610350590214123
    te_net: 0.02385803731943688
    strouhal: 0.5656217647387254
    t_steady: .nan
    joint_power_peak: 15.11706387088841
    tail_amplitude: 0.5686146927019538
    turn_rate: -1.4863339118153942e-10
    converged: true
    cycles: 4.25
    status: limit_cycle
    residual: 5.90461193560498e-10
    frequency: 0.9947404544918721
problem: null
provenance:
  command: 'swimmer study efficiency --work absolute --budget efficiency=100x300 --robot config/robots/eel12.yaml
    --out studies_eel12 --no-progress  # run efficiency/absolute_v1.00'
  seed: 9001
  algorithm: pso
  budget:
    population: 100
    iterations: 300
    evaluations: 30000
  fitness: 0.01961035059021411
  objective: efficiency
  parameterization: spline-a
  desired_speed: 1.0
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 51.4
