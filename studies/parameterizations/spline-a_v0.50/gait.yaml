gait:
  gait: spline
  period: 1.0007904141506496
  ramp_time: 1.0
  wavelength: 1.2799365111596674
  offset: 0.0
  nodes:
  - 0.0932667108858777
  - 0.016578788140060467
  - 0.011807601649298817
  - 0.15113151064596164
  - 0.4601435460961663
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.5000193533743806
    power_abs: 0.5173644980833249
    power_net: 0.247099887088863
    te_abs: 0.9664740337359781
    te_net: 2.0235515251148692
    strouhal: 0.37808733421836704
    t_steady: .nan
    joint_power_peak: 0.3149037714579668
    tail_amplitude: 0.1892004129481554
    turn_rate: 1.3652508843093173e-09
    converged: true
    cycles: 6.5
    status: limit_cycle
    residual: 2.048443925140786e-09
    power_abs_total: 0.36129425904257556
    frequency: 0.9992102101104551
problem: null
provenance:
  command: 'swimmer study parameterizations --out /work/rerun/studies --no-progress  # run parameterizations/spline-a_v0.50'
  seed: 10001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.9664740337359784
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.5
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 60.19
