name: unreachable_target_073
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
  xy: [0.3378, -0.4588]
  yaw: -2.0111
  role: pick
- name: c1
  model: pybullet/random_urdfs/668
  on: place_table
  xy: [0.6793, 0.6601]
  yaw: 3.0483
  role: clutter
- name: c2
  model: ycb/wood_block
  on: place_table
  xy: [0.5858, 0.3739]
  yaw: -0.1381
  role: clutter
- name: c3
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.8498, 0.4572]
  yaw: -1.7497
  role: clutter
- name: c4
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.9626, 0.3011]
  yaw: 0.0328
  role: clutter
- name: c5
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.4494, 0.6423]
  yaw: 2.0661
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 73
