# Parameters of the swimmer's four nodes (ROS 2 parameter-file layout), the defaults.
# The gait table (gait_table.*) comes from its own file, config/gait_table.yaml.
# Floating-point parameters must be written with a decimal point (5.0, not 5).
/**:
  ros__parameters:
    use_sim_time: true            # the plant publishes /clock
    robot: ""                     # robot description file (docs/own_robot.md); "": config/robots/thesis.yaml

plant:
  ros__parameters:
    real_time_factor: 1.0         # simulated s per wall s
    step_size: 0.005              # physics RK4 step [s]
    publish_rate: 20.0            # /clock, odom, joint_states, power [Hz of sim time]
    marker_rate: 10.0             # body_markers [Hz of sim time]; 0 = off
    initial_x: 0.0                # head link [m]
    initial_y: 0.0
    initial_heading: 0.0          # [rad]
    max_joint_angle: 2.0          # joint limits (.inf = none): trajectories beyond it are refused [rad]
    max_joint_velocity: 20.0      # refused beyond, saturated in the motion run [rad/s]
    max_joint_acceleration: 500.0 # refused beyond, saturated in the motion run [rad/s^2]
    max_joint_effort: 10.0        # saturated: the motion is slowed [N m]
    max_joint_power: 10.0         # saturated: the motion is slowed (thesis, eq. 5.4) [W]
    max_lead: 10.0                # trajectories stamped further ahead are refused [s]
    lockstep: false               # true: wait for the answer to each odometry before stepping
    lockstep_timeout: 0.5         # longest such wait [wall s]
    joint_prefix: joint_
    frame_id: odom
    child_frame_id: base_link     # center of mass, head-link yaw

gait_generator:
  ros__parameters:
    publish_rate: 10.0            # refresh when no set point arrives [Hz of sim time]
    horizon: 0.6                  # [s] (also the slack for late deliveries)
    point_interval: 0.05          # [s] (quintic between points: the 0.1 s command followers need < 0.1 s)
    joint_prefix: joint_
    compiled_motion: false        # true: numba (~0.1 ms a trajectory, +64 MiB), false: ~1 ms
    set_point_time_constant: 0.1  # [s]
    frequency_time_constant: 0.1
    offset_time_constant: 0.2
    engagement_time_constant: 0.1
    brake_time_constant: 0.1      # blend into the table's braking gait [s]
    max_offset: 0.3               # [rad]

speed_controller:
  ros__parameters:
    controller: feedforward       # or thesis (Fig. 5.8 as published, with the pid.* gains)
    pid.kp: 3.0                   # [s/m]   thesis Ch. 5.4.1
    pid.ki: 1.5                   # [1/m]
    pid.kd: 0.1                   # [s^2/m]
    pid.derivative_time_constant: 0.05
    pid.output_min: 0.0
    pid.output_max: 1.0
    frequency_rate: 0.5           # [Hz/s] thesis controller only
    feedforward.pid.kp: 5.5       # [s/m] effort around the table's efficient set point
    feedforward.pid.ki: 0.3       # [1/m]
    feedforward.pid.kd: 0.0
    feedforward.pid.derivative_time_constant: 0.05
    feedforward.pid.output_min: -2.0
    feedforward.pid.output_max: 1.0   # 1: the acceleration gait
    feedforward.pid.integral_limit: 0.1
    feedforward.brake_onset: 0.3
    feedforward.brake_span: 1.5
    feedforward.brake_damping: 2.0    # [s^2/m]
    feedforward.shrink_gain: 0.15
    feedforward.prediction: 0.6
    feedforward.slope_time_constant: 0.1  # [s]
    max_speed: 1.5                # largest accepted goal [m/s]

navigator:
  ros__parameters:
    turning: anticipate           # R* = max(lead_distance, lead_time * speed); thesis: fixed R*
    lead_distance: 1.0            # R* [m] (anticipate: its floor)
    lead_time: 2.5                # [s], anticipate only
    k_gamma: 0.25                 # thesis: 0.15 (with turning: thesis)
    gamma_max: 0.2                # [rad]
    gamma_sign: 1
    max_speed_ratio: 3.0
    default_speed: 0.5            # for waypoints with z = 0 [m/s]
    max_speed: 1.5                # [m/s]
    acceptance_radius: 0.5        # [m] (a Path cannot carry it; set it per mission)
    progress_rate: 2.0            # [Hz of sim time]
    max_coordinate: 10000.0       # missions with a waypoint's |x| or |y| beyond it are refused [m]
