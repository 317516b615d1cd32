name: unreachable_target_008
suite: unreachable_target
seed: 2024
level: 7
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.3842, -0.3125]
  yaw: -2.4413
  role: pick
- name: c1
  model: ycb/tumbler
  on: place_table
  xy: [0.8046, 0.491]
  yaw: -1.3529
  role: clutter
- name: c2
  model: pybullet/random_urdfs/740
  on: place_table
  xy: [0.6949, 0.3306]
  yaw: 2.5886
  role: clutter
- name: c3
  model: ycb/mug
  on: place_table
  xy: [0.5727, 0.6226]
  yaw: -1.7541
  role: clutter
- name: c4
  model: ycb/soup_can
  on: place_table
  xy: [0.4011, 0.6458]
  yaw: -2.5461
  role: clutter
- name: c5
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.9191, 0.2995]
  yaw: 1.2506
  role: clutter
- name: c6
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.5056, 0.4216]
  yaw: 1.5346
  role: clutter
- name: c7
  model: ycb/softball
  on: place_table
  xy: [0.7567, 0.6709]
  yaw: 2.8613
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 8
