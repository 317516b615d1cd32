name: unreachable_target_036
suite: unreachable_target
seed: 2024
level: 4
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
  xy: [0.4484, -0.348]
  yaw: 1.3174
  role: pick
- name: c1
  model: ycb/wood_block
  on: place_table
  xy: [0.8223, 0.4348]
  yaw: 1.0158
  role: clutter
- name: c2
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.618, 0.3065]
  yaw: -1.9709
  role: clutter
- name: c3
  model: ycb/coffee_can
  on: place_table
  xy: [0.5081, 0.567]
  yaw: -1.0815
  role: clutter
- name: c4
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.7074, 0.5967]
  yaw: -2.5598
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 36
