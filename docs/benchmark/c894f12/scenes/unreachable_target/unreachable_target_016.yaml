name: unreachable_target_016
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.3574, -0.5008]
  yaw: -1.5969
  role: pick
- name: c1
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.8834, 0.3319]
  yaw: -0.297
  role: clutter
- name: c2
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.7684, 0.5161]
  yaw: -0.1882
  role: clutter
- name: c3
  model: ycb/coffee_can
  on: place_table
  xy: [0.6042, 0.2652]
  yaw: -1.8468
  role: clutter
- name: c4
  model: ycb/softball
  on: place_table
  xy: [0.461, 0.4848]
  yaw: 0.8646
  role: clutter
- name: c5
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.4302, 0.6753]
  yaw: -0.5283
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 16
