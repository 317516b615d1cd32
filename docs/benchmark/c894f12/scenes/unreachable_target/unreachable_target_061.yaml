name: unreachable_target_061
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.4776, -0.4378]
  yaw: 0.3201
  role: pick
- name: c1
  model: ycb/tumbler
  on: place_table
  xy: [0.832, 0.3631]
  yaw: 0.9093
  role: clutter
- name: c2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.6116, 0.4561]
  yaw: 0.7035
  role: clutter
- name: c3
  model: ycb/mug
  on: place_table
  xy: [0.5225, 0.6486]
  yaw: -0.0919
  role: clutter
- name: c4
  model: ycb/chips_can
  on: place_table
  xy: [0.4295, 0.4883]
  yaw: -1.2578
  role: clutter
- name: c5
  model: pybullet/random_urdfs/198
  on: place_table
  xy: [0.7264, 0.6707]
  yaw: 3.1126
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 61
