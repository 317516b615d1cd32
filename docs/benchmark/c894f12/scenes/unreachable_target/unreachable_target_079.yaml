name: unreachable_target_079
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.3826, -0.3109]
  yaw: 0.2133
  role: pick
- name: c1
  model: ycb/soup_can
  on: place_table
  xy: [0.874, 0.5266]
  yaw: -1.6896
  role: clutter
- name: c2
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.7269, 0.379]
  yaw: 3.1137
  role: clutter
- name: c3
  model: ycb/gelatin_box
  on: place_table
  xy: [0.8939, 0.2675]
  yaw: -2.628
  role: clutter
- name: c4
  model: ycb/mug
  on: place_table
  xy: [0.6399, 0.6412]
  yaw: 0.3441
  role: clutter
- name: c5
  model: ycb/coffee_can
  on: place_table
  xy: [0.5706, 0.4403]
  yaw: 1.9115
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 79
