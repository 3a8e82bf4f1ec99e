gait:
  gait: fourier-wave
  period: 1.0019597146167885
  ramp_time: 1.0
  amplitudes:
  - 0.40797725851108996
  - 0.17081153396613458
  - 0.24454945385851667
  - 0.22589147509605484
  - 0.14286547382287115
  - 0.23685282696138438
  - 0.39526114292441505
  - 0.395422691350991
  - 0.22000197025905377
  phases:
  - 3.5481908917585936
  - 1.9849298085599256
  - 1.6544103595723247
  - 0.24894601194430777
  - 6.2214845741127345
  - 5.955754587224563
  - 5.586930375097926
  - 5.095011331887409
  - 4.422657945690777
metrics:
  steady:
    speed: 0.8008472853453377
    power_abs: 3.6027479638548656
    power_net: 1.9350116585608326
    te_abs: 0.22228790172944757
    te_net: 0.4138720724509582
    strouhal: 0.4369745245913124
    t_steady: .nan
    joint_power_peak: 1.2174350558490605
    tail_amplitude: 0.3506356636433033
    turn_rate: -1.0146897031479061e-07
    converged: true
    cycles: 4.3125
    status: limit_cycle
    residual: 2.693438473641647e-07
    power_abs_total: 2.083834314168203
    frequency: 0.9980441183530637
problem: null
provenance:
  command: 'swimmer study parameterizations --out /work/rerun/studies --no-progress  # run parameterizations/fourier-wave_v0.80'
  seed: 2001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.22228790172944757
  objective: efficiency
  parameterization: fourier-wave
  desired_speed: 0.8
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 44.28
