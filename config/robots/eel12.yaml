# An example of one's own robot (docs/own_robot.md): twelve links of 0.07 m (0.84 m in all),
# a slimmer cross-section than the thesis swimmer's, slightly heavier than water toward the
# head (a battery pack), and a tighter joint-angle limit.
name: eel12
body:
  n_links: 12
  link_length: 0.07
  major_diameter: 0.07
  minor_diameter: 0.035
  density: [1100.0, 1100.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0]
fluid:
  density: 1000.0
  drag_coefficient: 2.0
  added_mass_coefficient: 1.0
  friction_coefficient: 0.03
  moment_coefficient: 1.0
model:
  accel_perp: projected
  lateral_drag: center
  inertia: cylinder
joint_limits:
  max_joint_angle: 1.5
