# Simulation: sensing cameras, pictures and PyBullet physics.
defaults:
  - base_sim
  - _self_

camera:
  width: 320
  height: 240
  fov_deg: 55.0
  depth_noise_std: 0.0
  per_table: 3
  renderer: tiny
physics:
  time_step: 0.004166666666666667   # 1/240 s
  solver_iterations: 150
  object_friction: 1.5                # PyBullet multiplies the two coefficients: hand×object = 2.25
  hand_friction: 1.5
  contact_stiffness: 30000.0
  contact_damping: 100.0
