name: unreachable_target_037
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
  model: ycb/chips_can
  on: pick_table
  xy: [0.3155, -0.4627]
  yaw: 2.5984
  role: pick
- name: c1
  model: ycb/wood_block
  on: place_table
  xy: [0.935, 0.3862]
  yaw: 1.7783
  role: clutter
- name: c2
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.7589, 0.2566]
  yaw: -1.5414
  role: clutter
- name: c3
  model: ycb/tumbler
  on: place_table
  xy: [0.5705, 0.3502]
  yaw: 1.9398
  role: clutter
- name: c4
  model: ycb/gelatin_box
  on: place_table
  xy: [0.4719, 0.4605]
  yaw: -2.7421
  role: clutter
- name: c5
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6046, 0.6174]
  yaw: -1.349
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 37
