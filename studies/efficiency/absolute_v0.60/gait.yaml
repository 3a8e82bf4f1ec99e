gait:
  gait: spline
  period: 1.0000022691315353
  ramp_time: 1.0
  wavelength: 1.2444595024538876
  offset: 0.0
  nodes:
  - 0.18217426303328893
  - 0.004130127708680658
  - 0.05480782596011578
  - 0.235161235677298
  - 0.38264158988263725
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.6000005724261344
    power_abs: 1.0327158059849308
    power_net: 0.507977699410745
    te_abs: 0.5809929207521874
    te_net: 1.1811553403272153
    strouhal: 0.39254845817622486
    t_steady: .nan
    joint_power_peak: 0.6082499075932558
    tail_amplitude: 0.23552983405769262
    turn_rate: -4.056121077603142e-09
    converged: true
    cycles: 5.5
    status: limit_cycle
    residual: 7.86347811725112e-09
    power_abs_total: 0.6694672709554804
    frequency: 0.9999977308736137
problem: null
provenance:
  command: 'swimmer study efficiency --out /work/rerun/studies --no-progress  # run efficiency/absolute_v0.60'
  seed: 5001
  algorithm: pso
  budget:
    population: 200
    iterations: 600
    evaluations: 120000
  fitness: 0.5809929207521878
  objective: efficiency
  parameterization: spline-a
  desired_speed: 0.6
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 88.0
