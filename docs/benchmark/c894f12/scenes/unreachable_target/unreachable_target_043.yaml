name: unreachable_target_043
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
  xy: [0.4142, -0.3725]
  yaw: -1.0746
  role: pick
- name: c1
  model: ycb/cracker_box
  on: place_table
  xy: [0.6743, 0.5887]
  yaw: -2.9044
  role: clutter
- name: c2
  model: ycb/softball
  on: place_table
  xy: [0.4247, 0.5321]
  yaw: -1.3687
  role: clutter
- name: c3
  model: ycb/wood_block
  on: place_table
  xy: [0.8599, 0.4277]
  yaw: -1.4681
  role: clutter
- name: c4
  model: ycb/pudding_box
  on: place_table
  xy: [0.993, 0.2655]
  yaw: -0.9803
  role: clutter
- name: c5
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.8067, 0.2571]
  yaw: -1.8913
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 43
