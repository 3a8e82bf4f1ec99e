gait:
  gait: spline-ap
  period: 1.000270308277754
  ramp_time: 1.0
  nodes:
  - 0.22693254942193727
  - 0.3741696672779391
  - 0.17696400192740772
  - 0.15823094654873257
  - 0.2925516137134885
  phase_nodes:
  - 0.8438490624196681
  - 2.0007151305822717
  - 2.7929810867878357
  - 4.001764029091025
  - 6.045037556385962
  spline_bc: not-a-knot
metrics:
  steady:
    speed: 0.8000845705766914
    power_abs: 3.4876251419949775
    power_net: 1.8497529140548656
    te_abs: 0.22940669882859893
    te_net: 0.4325359157417497
    strouhal: 0.06684022488284073
    t_steady: .nan
    joint_power_peak: 1.4134602777861793
    tail_amplitude: 0.05349228812347134
    turn_rate: 1.0309086462203442e-07
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 3.062678843711915e-07
    power_abs_total: 2.0425009014646145
    frequency: 0.9997297647690658
problem: null
provenance:
  command: 'swimmer study parameterizations --out /work/rerun/studies --no-progress  # run parameterizations/spline-ap_v0.80'
  seed: 8001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.22940669882858833
  objective: efficiency
  parameterization: spline-ap
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 48.29
