name: unreachable_target_094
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
  model: ycb/sugar_box
  on: pick_table
  xy: [0.4612, -0.3481]
  yaw: -0.3844
  role: pick
- name: c1
  model: ycb/mug
  on: place_table
  xy: [0.6166, 0.597]
  yaw: 2.5092
  role: clutter
- name: c2
  model: ycb/tumbler
  on: place_table
  xy: [0.4527, 0.5094]
  yaw: -0.2178
  role: clutter
- name: c3
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.6646, 0.3831]
  yaw: -1.3906
  role: clutter
- name: c4
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.8336, 0.4874]
  yaw: -0.9367
  role: clutter
- name: c5
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.9271, 0.2471]
  yaw: 0.4114
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 94
