name: unreachable_target_011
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
  model: ycb/coffee_can
  on: pick_table
  xy: [0.3686, -0.467]
  yaw: -0.257
  role: pick
- name: c1
  model: ycb/sugar_box
  on: place_table
  xy: [0.7281, 0.4636]
  yaw: 0.8093
  role: clutter
- name: c2
  model: ycb/pitcher
  on: place_table
  xy: [0.627, 0.6263]
  yaw: -2.8895
  role: clutter
- name: c3
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.8459, 0.3868]
  yaw: -0.6804
  role: clutter
- name: c4
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.9579, 0.2335]
  yaw: -0.2983
  role: clutter
- name: c5
  model: ycb/cracker_box
  on: place_table
  xy: [0.6392, 0.2615]
  yaw: -2.968
  role: clutter
- name: c6
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.3978, 0.6465]
  yaw: 2.0672
  role: clutter
- name: c7
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.8648, 0.5928]
  yaw: 0.7793
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 11
