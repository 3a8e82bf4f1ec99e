gait:
  gait: spline
  period: 1.8298835640533355
  ramp_time: 1.0
  wavelength: 1.5524590408805092
  offset: 0.0
  nodes:
  - 0.07141554640885384
  - 9.431049900306388e-05
  - 0.0015601985908178981
  - 0.039267030415361455
  - 0.46443223431445424
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.20001946538111712
    power_abs: 0.02783802637226806
    power_net: 0.012065198454926823
    te_abs: 7.185116599371224
    te_net: 16.578215943015774
    strouhal: 0.34506526301755114
    t_steady: .nan
    joint_power_peak: 0.023208035476810836
    tail_amplitude: 0.126298141675376
    turn_rate: -9.519791515244547e-08
    converged: true
    cycles: 6.6875
    status: limit_cycle
    residual: 3.5229521509499623e-07
    power_abs_total: 0.02460444406861235
    frequency: 0.5464828580595159
problem: null
provenance:
  command: 'swimmer study parameterizations --out /work/rerun/studies --no-progress  # run parameterizations/spline-a_v0.20'
  seed: 9001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 7.185116599371258
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.2
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 60.42
