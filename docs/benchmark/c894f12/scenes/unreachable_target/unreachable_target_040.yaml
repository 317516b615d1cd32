name: unreachable_target_040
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
  model: ycb/coffee_can
  on: pick_table
  xy: [0.3844, -0.3342]
  yaw: -1.0897
  role: pick
- name: c1
  model: ycb/softball
  on: place_table
  xy: [0.8736, 0.5705]
  yaw: 2.0655
  role: clutter
- name: c2
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.7059, 0.5374]
  yaw: -2.9795
  role: clutter
- name: c3
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.9616, 0.3994]
  yaw: -2.1634
  role: clutter
- name: c4
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.5117, 0.6563]
  yaw: 2.0801
  role: clutter
- name: c5
  model: pybullet/random_urdfs/236
  on: place_table
  xy: [0.7082, 0.3154]
  yaw: 2.0813
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 40
