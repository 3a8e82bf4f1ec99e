gait:
  gait: fourier-wave
  period: 1.0033694936537332
  ramp_time: 1.0
  amplitudes:
  - 0.4920900610971631
  - 0.29502141672850596
  - 0.18232027836775438
  - 0.0037395037729101334
  - 0.018538519362881947
  - 0.0014052066256273338
  - 0.01468192696943469
  - 0.0628406701378057
  - 0.07040142761688849
  phases:
  - 2.999391852724178
  - 3.8204700996162204
  - 4.140031358176612
  - 4.070149124715886
  - 4.859004859447622
  - 4.842801813897169
  - 5.414660827224321
  - 0.25554819918472027
  - 0.8494201060671217
metrics:
  steady:
    speed: 0.5002178573631111
    power_abs: 0.507498842101652
    power_net: 0.23430094064191426
    te_abs: 0.9856531993090094
    te_net: 2.1349374697031274
    strouhal: 0.02772650462643392
    t_steady: .nan
    joint_power_peak: 0.38403496732197023
    tail_amplitude: 0.01391602523026024
    turn_rate: 2.3486562719705247e-08
    converged: true
    cycles: 9.1875
    status: limit_cycle
    residual: 2.2071560643316058e-07
    power_abs_total: 0.3575924918349143
    frequency: 0.9966418217067141
problem: null
provenance:
  command: 'swimmer study parameterizations --out /work/rerun/studies --no-progress  # run parameterizations/fourier-wave_v0.50'
  seed: 1001
  algorithm: pso
  budget:
    population: 200
    iterations: 300
    evaluations: 60000
  fitness: 0.9856531993090094
  objective: efficiency
  parameterization: fourier-wave
  desired_speed: 0.5
  work: absolute
  swimmer_ros_version: 0.1.0
  compute_seconds: 61.7
