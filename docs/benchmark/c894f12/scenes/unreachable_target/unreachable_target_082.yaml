name: unreachable_target_082
suite: unreachable_target
seed: 2024
level: 5
tables:
- name: pick_table
  center: [0.55, -0.45]
  size: [0.6, 0.5]
  top_z: 0.0
- name: place_table
  center: [0.7, 0.45]
  size: [0.8, 0.6]
  top_z: 0.0
objects:
- name: pick
  model: ycb/potted_meat_can
  on: pick_table
  xy: [0.4118, -0.2971]
  yaw: -1.2692
  role: pick
- name: c1
  model: ycb/softball
  on: place_table
  xy: [0.8243, 0.4856]
  yaw: -2.9643
  role: clutter
- name: c2
  model: ycb/sugar_box
  on: place_table
  xy: [0.8531, 0.232]
  yaw: 1.5712
  role: clutter
- name: c3
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.589, 0.5479]
  yaw: 0.4934
  role: clutter
- name: c4
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.6141, 0.294]
  yaw: -1.6464
  role: clutter
- name: c5
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.739, 0.65]
  yaw: -1.8869
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 82
