name: unreachable_target_013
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
  model: ycb/soup_can
  on: pick_table
  xy: [0.4824, -0.3012]
  yaw: 0.3798
  role: pick
- name: c1
  model: ycb/bleach_cleanser
  on: place_table
  xy: [0.8525, 0.3943]
  yaw: 1.2391
  role: clutter
- name: c2
  model: pybullet/random_urdfs/745
  on: place_table
  xy: [0.7819, 0.5911]
  yaw: 1.788
  role: clutter
- name: c3
  model: ycb/sugar_box
  on: place_table
  xy: [0.9142, 0.2002]
  yaw: -2.9199
  role: clutter
- name: c4
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.5119, 0.5227]
  yaw: -2.677
  role: clutter
- name: c5
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.6536, 0.2966]
  yaw: 2.0948
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 13
