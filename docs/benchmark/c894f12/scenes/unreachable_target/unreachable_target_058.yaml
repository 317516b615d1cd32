name: unreachable_target_058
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
  model: ycb/mug
  on: pick_table
  xy: [0.4495, -0.4525]
  yaw: 1.3813
  role: pick
- name: c1
  model: ycb/softball
  on: place_table
  xy: [0.8728, 0.5142]
  yaw: -1.1941
  role: clutter
- name: c2
  model: ycb/sugar_box
  on: place_table
  xy: [0.6324, 0.4575]
  yaw: -0.6943
  role: clutter
- name: c3
  model: ycb/pitcher
  on: place_table
  xy: [0.4972, 0.6663]
  yaw: -3.0901
  role: clutter
- name: c4
  model: pybullet/random_urdfs/067
  on: place_table
  xy: [0.6771, 0.2549]
  yaw: 2.0764
  role: clutter
- name: c5
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.9653, 0.2656]
  yaw: 2.1721
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 58
